#pragma once

// What the screenshot tools share: letting the event loop run, and saving a widget as a PNG whose
// path is printed (take.sh lists what it made).
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QWidget>

#include <cstdio>

namespace imulab::shots {

/// Runs the event loop for `ms` (queued replots, timers).
inline void pause(int ms)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms)
        QApplication::processEvents(QEventLoop::AllEvents, 20);
}

/// Saves `w` as DIR/NAME after the queued replots, and prints the path.
inline void shoot(QWidget *w, const QString &dir, const QString &name)
{
    pause(300);
    w->grab().save(QDir(dir).filePath(name));
    std::printf("%s\n", qPrintable(QDir(dir).filePath(name)));
    std::fflush(stdout);
}

} // namespace imulab::shots
