#pragma once

#include <QSqlDatabase>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace imulab::store {

class Engine;

/// One forward-only schema step: run `statements` on a file at version `version - 1` to reach `version`.
/// Steps are history: once released, a step is never edited, only followed by a new one.
struct Migration
{
    int version;
    QString description;
    QStringList statements;
    /// What the engine does after the statements, in the same transaction (a constraint it cannot
    /// alter with a statement); empty for most steps.
    std::function<bool(const QSqlDatabase &db, QString *error)> after = {};
};

/// Every schema step, oldest first, in `engine`'s dialect. The last one's version is the schema this build
/// writes; the steps and their versions are the same on every engine.
std::vector<Migration> migrations(const Engine &engine);
/// The schema version this build writes (PRAGMA user_version).
int currentSchemaVersion();

} // namespace imulab::store
