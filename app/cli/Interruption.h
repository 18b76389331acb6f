#pragma once

namespace imulab::cli {

/// While one lives, SIGINT and SIGTERM only set a flag that the command polls, so an interrupted
/// run stops as any other stop (the last samples sent or stored, the summary printed); the handlers
/// before it come back after.
class Interruption
{
public:
    Interruption();
    ~Interruption();
    Interruption(const Interruption &) = delete;
    Interruption &operator=(const Interruption &) = delete;

    [[nodiscard]] static bool requested();

private:
    void (*m_int)(int);
    void (*m_term)(int);
};

} // namespace imulab::cli
