#include "AppLog.h"

#include <QDir>
#include <QFile>
#include <QString>
#include <QtGlobal>

#include <cstdio>
#include <unistd.h>

namespace imulab::ui {

namespace {
void handler(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    if (message.startsWith(QLatin1String("This plugin does not support")))
        return;
    const char *level = "";
    switch (type) {
    case QtDebugMsg: level = "debug"; break;
    case QtInfoMsg: level = "info"; break;
    case QtWarningMsg: level = "warning"; break;
    case QtCriticalMsg: level = "critical"; break;
    case QtFatalMsg: level = "fatal"; break;
    }
    const QByteArray category = context.category && qstrcmp(context.category, "default") != 0
                                    ? QByteArray(context.category) + ": "
                                    : QByteArray();
    std::fprintf(stderr, "imulab: %s: %s%s\n", level, category.constData(), message.toLocal8Bit().constData());
}
} // namespace

void installMessageHandler() { qInstallMessageHandler(handler); }

} // namespace imulab::ui
