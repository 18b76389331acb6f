#pragma once
// A pseudo-terminal opened in the test process: the "device" end (master) is written by the test, the
// port end is reached through a symlink so a hang-up and a new pty look like the same device returning.

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <poll.h>
#include <string>
#include <termios.h>
#include <unistd.h>

class PtyDevice
{
public:
    explicit PtyDevice(QString linkPath) : m_link(std::move(linkPath)) {}
    ~PtyDevice() { hangUp(); }
    PtyDevice(const PtyDevice &) = delete;
    PtyDevice &operator=(const PtyDevice &) = delete;

    /// Creates a pty and points the symlink at its slave; false on failure.
    bool plugIn()
    {
        m_master = posix_openpt(O_RDWR | O_NOCTTY);
        if (m_master < 0 || grantpt(m_master) != 0 || unlockpt(m_master) != 0)
            return false;
        // Not inherited by a child (an imulab-cli under test): a hang-up must close the last master.
        ::fcntl(m_master, F_SETFD, FD_CLOEXEC);
        const char *name = ptsname(m_master);
        if (!name)
            return false;
        m_slave = QString::fromLocal8Bit(name);
        // Raw from the start (PROTOCOLS.md §5): no echo, no CR/LF translation before the port's own setup.
        const int slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (slave >= 0) {
            termios tio{};
            if (tcgetattr(slave, &tio) == 0) {
                cfmakeraw(&tio);
                tcsetattr(slave, TCSANOW, &tio);
            }
            ::close(slave);
        }
        const QByteArray tmp = QFile::encodeName(m_link + QStringLiteral(".new"));
        ::unlink(tmp.constData());
        if (::symlink(name, tmp.constData()) != 0)
            return false;
        return ::rename(tmp.constData(), QFile::encodeName(m_link).constData()) == 0; // atomic replace
    }

    /// Closes the master: the port end sees a hang-up, and the slave node and its link go away, as
    /// udev removes a pulled adapter's node. The freed pty number may be handed at once to another
    /// test's pty (ctest runs two at a time); a link left pointing at it would connect this test's
    /// reader to that device, and two readers would split its bytes.
    void hangUp()
    {
        if (m_master >= 0)
            ::unlink(QFile::encodeName(m_link).constData());
        if (m_master >= 0)
            ::close(m_master);
        m_master = -1;
    }

    /// Writes everything, waiting while the pty buffer is full (the reader applies back-pressure).
    bool write(const std::string &bytes)
    {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(m_master, bytes.data() + done, bytes.size() - done);
            if (n > 0) {
                done += std::size_t(n);
            } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
                pollfd p{m_master, POLLOUT, 0};
                ::poll(&p, 1, 50);
            } else {
                return false;
            }
        }
        return true;
    }

    [[nodiscard]] QString slavePath() const { return m_slave; }
    [[nodiscard]] QString linkPath() const { return m_link; }

private:
    QString m_link;
    QString m_slave;
    int m_master = -1;
};
