// One exit status per meaning: what a case program's catch (...) returns for each exception, and
// the refusals of the options every case shares.
#include "command_line.h"
#include "stop_request.h"

#include <gtest/gtest.h>

#include <csignal>
#include <new>

using namespace bodyfit;

namespace
{
template <typename Exception>
int statusOf(const Exception &exception)
{
    try
    {
        throw exception;
    }
    catch (...)
    {
        return exitStatusOfCurrentException("internal error");
    }
}

std::string parseError(std::vector<std::string> words)
{
    std::vector<char *> argv;
    for (std::string &word : words)
        argv.push_back(word.data());
    try
    {
        CommandLine(words.front(), RunOptions{}).parse(int(argv.size()), argv.data());
    }
    catch (const InputError &error)
    {
        return error.what();
    }
    return "";
}
} // namespace

TEST(ExitStatus, IsOneMeaningEach)
{
    EXPECT_EQ(statusOf(InputError("bad")), exit_status::bad_input);
    EXPECT_EQ(statusOf(std::bad_alloc()), exit_status::bad_input);
    EXPECT_EQ(statusOf(NumericalBreakdown("density turned NaN")), exit_status::breakdown);
    EXPECT_EQ(statusOf(RunInterrupted(SIGINT, "stopped")), 128 + SIGINT);
    EXPECT_EQ(statusOf(RunInterrupted(SIGTERM, "stopped")), 128 + SIGTERM);
    EXPECT_EQ(statusOf(std::logic_error("a bug")), exit_status::internal_error);
}

TEST(CommandLine, RefusesAStrayWordAndASeedThatIsNoWholeNumber)
{
    EXPECT_NE(parseError({"case", "stray"}).find("too many positional options"), std::string::npos);
    for (const std::string seed : {"-1", "1.5", "", "18446744073709551616", "7x"})
        EXPECT_NE(parseError({"case", "--seed", seed}).find("--seed must be a whole number >= 0"), std::string::npos) << seed;
    EXPECT_EQ(parseError({"case", "--seed", "18446744073709551615"}), "");
}

// Boost's own message would expand these without end; they are quoted as typed.
TEST(CommandLine, QuotesAnOptionOrValueThatReadsLikeAPlaceholder)
{
    EXPECT_EQ(parseError({"case", "--x%original_token%"}),
              "unrecognised option '--x%original_token%' (see --help)");
    EXPECT_EQ(parseError({"case", "--steps", "3%value%"}),
              "the argument ('3%value%') for option '--steps' is invalid (see --help)");
    EXPECT_EQ(parseError({"case", "--%canonical_option%"}),
              "unrecognised option '--%canonical_option%' (see --help)");
    EXPECT_EQ(parseError({"case", "--steps"}), "the required argument for option '--steps' is missing (see --help)");
}

TEST(StopRequest, NoneUntilASignalArrives)
{
    stopOnSignal();
    EXPECT_EQ(stopRequested(), 0);
    EXPECT_NO_THROW(throwIfStopRequested("here"));
}
