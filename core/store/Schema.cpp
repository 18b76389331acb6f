#include "store/Schema.h"

#include "store/Engine.h"

namespace imulab::store {

namespace {

// Version 1: the whole procedure of De Pasquale & Somà (2010). Times of day are ISO 8601 UTC text;
// every physical quantity is SI (m/s², rad/s, s, °C, Hz). JSON columns hold open-ended settings.
// The column types the engines spell differently are placeholders ${key} ${int} ${real} ${bool} ${blob},
// filled in from the engine (render()): SQLite gets exactly the text the first release wrote.
const char *const kVersion1Tables[] = {
    R"(CREATE TABLE units(
        id ${key},
        serial TEXT NOT NULL UNIQUE CHECK(length(serial) > 0),
        model TEXT NOT NULL DEFAULT '',
        manufacturer TEXT NOT NULL DEFAULT '',
        accel_range ${real},            -- m/s², full scale (±)
        gyro_range ${real},             -- rad/s, full scale (±)
        notes TEXT NOT NULL DEFAULT '',
        created_at TEXT NOT NULL,
        updated_at TEXT NOT NULL))",
    R"(CREATE TABLE sessions(
        id ${key},
        unit_id ${int} NOT NULL REFERENCES units(id),
        operator TEXT NOT NULL DEFAULT '',
        procedure TEXT NOT NULL DEFAULT 'de-pasquale-soma-2010',
        status TEXT NOT NULL DEFAULT 'planned'
            CHECK(status IN ('planned', 'running', 'complete', 'aborted')),
        started_at TEXT,
        ended_at TEXT,
        notes TEXT NOT NULL DEFAULT '',
        created_at TEXT NOT NULL))",
    "CREATE INDEX sessions_unit ON sessions(unit_id)",
    R"(CREATE TABLE steps(
        id ${key},
        session_id ${int} NOT NULL REFERENCES sessions(id),
        position ${int} NOT NULL,
        kind TEXT NOT NULL,          -- six_position, static_allan, signal_tests, vibration, ..._after, comparison
        status TEXT NOT NULL DEFAULT 'pending'
            CHECK(status IN ('pending', 'running', 'done', 'failed', 'skipped')),
        started_at TEXT,
        ended_at TEXT,
        notes TEXT NOT NULL DEFAULT '',
        UNIQUE(session_id, position)))",
    R"(CREATE TABLE recordings(
        id ${key},
        unit_id ${int} NOT NULL REFERENCES units(id),
        session_id ${int} REFERENCES sessions(id),
        step_id ${int} REFERENCES steps(id),
        source_kind TEXT NOT NULL CHECK(source_kind IN ('virtual', 'serial', 'import')),
        source TEXT NOT NULL DEFAULT '{}', -- JSON: preset and seed, port + protocol + settings, or file
        sample_rate ${real} NOT NULL CHECK(sample_rate > 0),
        has_temperature ${bool} NOT NULL DEFAULT 0,
        started_at TEXT NOT NULL,
        ended_at TEXT,
        t_first ${real},                -- s, source time of the first stored sample
        t_last ${real},
        sample_count ${int} NOT NULL DEFAULT 0,
        chunk_count ${int} NOT NULL DEFAULT 0,
        frames ${int} NOT NULL DEFAULT 0,
        checksum_errors ${int} NOT NULL DEFAULT 0,
        missing_samples ${int} NOT NULL DEFAULT 0,
        gaps ${int} NOT NULL DEFAULT 0,
        reconnects ${int} NOT NULL DEFAULT 0,
        status TEXT NOT NULL DEFAULT 'recording'
            CHECK(status IN ('recording', 'complete', 'interrupted')),
        error TEXT NOT NULL DEFAULT '',
        content_hash TEXT,           -- hex SHA-256 over the chunks' SHA-256 digests, in order
        notes TEXT NOT NULL DEFAULT ''))",
    "CREATE INDEX recordings_unit ON recordings(unit_id)",
    "CREATE INDEX recordings_session ON recordings(session_id)",
    R"(CREATE TABLE recording_channels(
        recording_id ${int} NOT NULL REFERENCES recordings(id),
        position ${int} NOT NULL,   -- order of the channel's array inside each chunk blob
        name TEXT NOT NULL,
        unit TEXT NOT NULL,
        PRIMARY KEY(recording_id, position)))",
    // About one second of samples per row: channel arrays one after another, little-endian doubles,
    // then the device counters as little-endian uint64.
    R"(CREATE TABLE chunks(
        id ${key},
        recording_id ${int} NOT NULL REFERENCES recordings(id),
        seq ${int} NOT NULL,
        t0 ${real} NOT NULL,
        t1 ${real} NOT NULL,
        n ${int} NOT NULL CHECK(n > 0),
        sha256 ${blob} NOT NULL,
        data ${blob} NOT NULL,
        UNIQUE(recording_id, seq)))",
    "CREATE INDEX chunks_time ON chunks(recording_id, t1)",
    // Min/max pyramid for plotting: level 0 summarises one chunk, level k groups 16^k chunks.
    R"(CREATE TABLE overview(
        recording_id ${int} NOT NULL REFERENCES recordings(id),
        level ${int} NOT NULL,
        first_seq ${int} NOT NULL,
        last_seq ${int} NOT NULL,
        t0 ${real} NOT NULL,
        t1 ${real} NOT NULL,
        n ${int} NOT NULL,
        minmax ${blob} NOT NULL,        -- per value channel: min, max (little-endian doubles)
        PRIMARY KEY(recording_id, level, first_seq)))",
    R"(CREATE TABLE segments(
        id ${key},
        recording_id ${int} NOT NULL REFERENCES recordings(id),
        t_start ${real} NOT NULL,
        t_end ${real} NOT NULL CHECK(t_end >= t_start),
        label TEXT NOT NULL,         -- +x, -x, +y, -y, +z, -z for the six-position test
        kind TEXT NOT NULL DEFAULT 'position'))",
    "CREATE INDEX segments_recording ON segments(recording_id)",
    R"(CREATE TABLE results(
        id ${key},
        kind TEXT NOT NULL CHECK(kind IN ('calibration', 'allan')),
        unit_id ${int} NOT NULL REFERENCES units(id),
        session_id ${int} REFERENCES sessions(id),
        step_id ${int} REFERENCES steps(id),
        parameters TEXT NOT NULL,    -- JSON, SI units
        coefficients TEXT NOT NULL,  -- JSON, SI units
        inputs_hash TEXT NOT NULL,   -- hex SHA-256 over the inputs' content hashes, in order
        software_version TEXT NOT NULL,
        created_at TEXT NOT NULL,
        created_by TEXT NOT NULL,
        supersedes ${int} REFERENCES results(id),
        reason TEXT NOT NULL DEFAULT ''))",
    R"(CREATE TABLE result_inputs(
        result_id ${int} NOT NULL REFERENCES results(id),
        position ${int} NOT NULL,
        recording_id ${int} NOT NULL REFERENCES recordings(id),
        content_hash TEXT NOT NULL,
        PRIMARY KEY(result_id, position)))",
    R"(CREATE TABLE allan_points(
        result_id ${int} NOT NULL REFERENCES results(id),
        channel TEXT NOT NULL,
        tau ${real} NOT NULL,           -- s
        adev ${real} NOT NULL,          -- channel unit
        adev_error ${real},
        clusters ${int},
        PRIMARY KEY(result_id, channel, tau)))",
    R"(CREATE TABLE audit_log(
        id ${key},
        at TEXT NOT NULL,
        actor TEXT NOT NULL,
        action TEXT NOT NULL,
        entity TEXT NOT NULL,
        entity_id ${int},
        details TEXT NOT NULL DEFAULT '{}'))",
    "CREATE INDEX audit_entity ON audit_log(entity, entity_id)",
};

/// What version 1 makes the database refuse: results and the audit trail are evidence, raw samples too.
struct Refusal
{
    const char *name;
    const char *table;
    Engine::Change change;
    const char *message;
};
const Refusal kVersion1Refusals[] = {
    {"results_immutable", "results", Engine::Change::Update, "results are never edited; store a correction as a new result"},
    {"results_undeletable", "results", Engine::Change::Delete, "results are never deleted"},
    {"result_inputs_immutable", "result_inputs", Engine::Change::Update, "result inputs are never edited"},
    {"allan_points_immutable", "allan_points", Engine::Change::Update, "Allan curves are never edited"},
    {"audit_immutable", "audit_log", Engine::Change::Update, "the audit log is append-only"},
    {"audit_undeletable", "audit_log", Engine::Change::Delete, "the audit log is append-only"},
    {"chunks_immutable", "chunks", Engine::Change::Update, "raw samples are never edited"},
};

QString render(const char *text, const Engine &engine)
{
    QString sql = QString::fromUtf8(text);
    const std::pair<const char *, Engine::Column> types[] = {
        {"${key}", Engine::Column::Key},   {"${int}", Engine::Column::Integer}, {"${real}", Engine::Column::Real},
        {"${bool}", Engine::Column::Boolean}, {"${blob}", Engine::Column::Blob},
    };
    for (const auto &[placeholder, type] : types)
        sql.replace(QLatin1String(placeholder), engine.columnType(type));
    Q_ASSERT(!sql.contains(QLatin1String("${")));
    return sql;
}

QStringList version1(const Engine &engine)
{
    QStringList out;
    for (const char *table : kVersion1Tables)
        out << render(table, engine);
    for (const Refusal &r : kVersion1Refusals)
        out << engine.refusal(QLatin1String(r.name), QLatin1String(r.table), r.change, QLatin1String(r.message));
    return out;
}

// Version 2: the session as a campaign. A session names the template it was made from (empty: made
// before campaigns); a step holds its parameters (JSON, SI, editable until it starts), the operator who
// last moved it and the reason given for a skip, a redo or an order exception (the audit log keeps
// every one of them) and what it has done so far (JSON: shaker time credited per section, signal-test
// runs recorded), written as it runs, so a reopened campaign resumes there. A redone step's old results stay, superseded by the new ones (results.supersedes).
const char *const kVersion2[] = {
    "ALTER TABLE sessions ADD COLUMN template TEXT NOT NULL DEFAULT ''",
    "ALTER TABLE steps ADD COLUMN parameters TEXT NOT NULL DEFAULT '{}'",
    "ALTER TABLE steps ADD COLUMN operator TEXT NOT NULL DEFAULT ''",
    "ALTER TABLE steps ADD COLUMN reason TEXT NOT NULL DEFAULT ''",
    "ALTER TABLE steps ADD COLUMN state TEXT NOT NULL DEFAULT '{}'",
};

QStringList version2()
{
    QStringList out;
    for (const char *statement : kVersion2)
        out << QString::fromUtf8(statement);
    return out;
}

// Version 3: each chunk also holds the SHA-256 of each of its columns (t, each value channel, the
// counters), so a read checks exactly the bytes it takes: an Allan analysis of three channels hashes
// three eighths of a chunk, not all of it (bench_stored_allan). NULL in a chunk written before: a
// read then checks the whole chunk's digest, as it did.
QStringList version3(const Engine &engine) { return {render("ALTER TABLE chunks ADD COLUMN column_sha256 ${blob}", engine)}; }

// Version 4: the vibration tracker's event log (issue 16): what happened at the shaker during a
// campaign's vibration step, one row per event, in UTC, with who logged it and when. Append-only like
// the audit log; a correction is a new row naming the one it replaces (`corrects`).
const char *const kVersion4Table = R"(CREATE TABLE vibration_events(
        id ${key},
        step_id ${int} NOT NULL REFERENCES steps(id),
        utc TEXT NOT NULL,              -- when it happened, ISO 8601 UTC
        operator TEXT NOT NULL,
        axis TEXT NOT NULL,             -- x, y, z (the shaker's)
        section TEXT NOT NULL,          -- functional-1, endurance, functional-2
        type TEXT NOT NULL,             -- start, pause, resume, level, alarm, abort, complete, dut-failure, inspection, note, decision
        reason TEXT NOT NULL DEFAULT '',
        level_db ${real},               -- relative to the profile; NULL when not given
        text TEXT NOT NULL DEFAULT '',
        corrects ${int} REFERENCES vibration_events(id),
        logged_at TEXT NOT NULL))";

QStringList version4(const Engine &engine)
{
    QStringList out{render(kVersion4Table, engine),
                    QStringLiteral("CREATE INDEX vibration_events_step ON vibration_events(step_id, utc)")};
    out << engine.refusal(QStringLiteral("vibration_events_immutable"), QStringLiteral("vibration_events"), Engine::Change::Update,
                          QStringLiteral("the vibration log is append-only; log a correction as a new event"));
    out << engine.refusal(QStringLiteral("vibration_events_undeletable"), QStringLiteral("vibration_events"), Engine::Change::Delete,
                          QStringLiteral("the vibration log is append-only"));
    return out;
}

// Version 5: signal-test results (issue 17): the results' kind may be 'signal_test', one run's
// figures (the run's plan in parameters, the figures in coefficients, its recording as input).
const char *const kResultKindsBefore5 = "CHECK(kind IN ('calibration', 'allan'))";
const char *const kResultKinds5 = "CHECK(kind IN ('calibration', 'allan', 'signal_test'))";

// Version 6: the campaign's comparison and verdict (issue 18): kind 'comparison', its criteria in
// parameters, the comparison in coefficients, the recordings it read as inputs.
const char *const kResultKinds6 = "CHECK(kind IN ('calibration', 'allan', 'signal_test', 'comparison'))";

// Version 7: the reports issued (issue 19): which PDF was made of a session, when, by whom, with
// its SHA-256, so "is this the report we issued?" has an answer. Never edited, never deleted.
const char *const kVersion7Table = R"(CREATE TABLE reports(
        id ${key},
        session_id ${int} NOT NULL REFERENCES sessions(id),
        sha256 TEXT NOT NULL,           -- hex SHA-256 of the PDF's bytes
        bytes ${int} NOT NULL,
        pages ${int} NOT NULL,
        paper TEXT NOT NULL,            -- a4, letter
        file_name TEXT NOT NULL,        -- where it was written, as given
        software_version TEXT NOT NULL,
        created_at TEXT NOT NULL,
        created_by TEXT NOT NULL))";

QStringList version7(const Engine &engine)
{
    QStringList out{render(kVersion7Table, engine), QStringLiteral("CREATE INDEX reports_session ON reports(session_id)")};
    out << engine.refusal(QStringLiteral("reports_immutable"), QStringLiteral("reports"), Engine::Change::Update,
                          QStringLiteral("an issued report is never edited; make a new one"));
    out << engine.refusal(QStringLiteral("reports_undeletable"), QStringLiteral("reports"), Engine::Change::Delete,
                          QStringLiteral("an issued report is never deleted"));
    return out;
}

constexpr int kCurrentVersion = 7;

} // namespace

std::vector<Migration> migrations(const Engine &engine)
{
    std::vector<Migration> steps = {
        {1, QStringLiteral("units, sessions and steps, chunked recordings with an overview pyramid, results, audit log"),
         version1(engine)},
        {2, QStringLiteral("campaigns: the session's template, each step's parameters, operator, reason and state"), version2()},
        {3, QStringLiteral("a SHA-256 digest per chunk column, so a read checks only the channels it takes"), version3(engine)},
        {4, QStringLiteral("the vibration tracker's append-only event log"), version4(engine)},
        {5, QStringLiteral("signal-test results"), {}, [&engine](const QSqlDatabase &db, QString *error) {
             return engine.replaceCheck(db, QStringLiteral("results"), QLatin1String(kResultKindsBefore5),
                                        QLatin1String(kResultKinds5), error);
         }},
        {6, QStringLiteral("comparison results"), {}, [&engine](const QSqlDatabase &db, QString *error) {
             return engine.replaceCheck(db, QStringLiteral("results"), QLatin1String(kResultKinds5), QLatin1String(kResultKinds6), error);
         }},
        {7, QStringLiteral("the reports issued, with their SHA-256"), version7(engine)},
    };
    Q_ASSERT(steps.back().version == kCurrentVersion);
    return steps;
}

int currentSchemaVersion() { return kCurrentVersion; }

} // namespace imulab::store
