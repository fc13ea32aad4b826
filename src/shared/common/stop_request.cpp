#include "stop_request.h"
#include "bodyfit_error.h"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace bodyfit
{
namespace
{
std::atomic<int> received_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

void onSignal(int signal_number)
{
    if (received_signal.exchange(signal_number) != 0)
        ::_exit(128 + signal_number); // the second: at once
}
} // namespace

void stopOnSignal()
{
    struct sigaction action = {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int stopRequested() { return received_signal.load(); }

void throwIfStopRequested(const std::string &where)
{
    if (const int signal_number = received_signal.load())
        throw RunInterrupted(signal_number, std::string(signal_number == SIGINT ? "SIGINT" : "SIGTERM") + " received; the run stopped " +
                                                where + ", every file it wrote whole");
}
} // namespace bodyfit
