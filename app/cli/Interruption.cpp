#include "cli/Interruption.h"

#include <atomic>
#include <csignal>

namespace imulab::cli {

namespace {
std::atomic<bool> g_requested{false}; // lock-free, so a signal handler may set it
void onSignal(int) { g_requested = true; }
} // namespace

Interruption::Interruption()
{
    g_requested = false;
    m_int = std::signal(SIGINT, onSignal);
    m_term = std::signal(SIGTERM, onSignal);
}

Interruption::~Interruption()
{
    std::signal(SIGINT, m_int);
    std::signal(SIGTERM, m_term);
}

bool Interruption::requested() { return g_requested; }

} // namespace imulab::cli
