// The process-wide list of files written whole, and how a run prints it.
#include "atomic_file.h"
#include "written_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

using namespace bodyfit;

namespace
{
std::string writeFile(const std::string &path)
{
    AtomicFileWriter file(path);
    file.stream() << "x";
    file.commit();
    return path;
}

bool listed(const std::string &path)
{
    const std::vector<std::string> files = filesWritten();
    return std::find(files.begin(), files.end(), path) != files.end();
}
} // namespace

TEST(WrittenFiles, CommittedFilesAreListedOnceAndAbandonedOnesNot)
{
    const std::string folder = std::string(BODYFIT_TEST_DATA_DIR) + "/written_files";
    createDirectories(folder);
    const std::string whole = writeFile(folder + "/whole.csv");
    writeFile(whole); // written again: still one entry
    const std::vector<std::string> files = filesWritten();
    EXPECT_EQ(std::count(files.begin(), files.end(), whole), 1);
    {
        AtomicFileWriter abandoned(folder + "/abandoned.csv");
        abandoned.stream() << "never committed";
    }
    EXPECT_FALSE(listed(folder + "/abandoned.csv"));
    EXPECT_FALSE(std::filesystem::exists(folder + "/abandoned.csv"));
}

TEST(WrittenFiles, ASnapshotSeriesIsPrintedAsFirstLastAndCount)
{
    const std::string folder = std::string(BODYFIT_TEST_DATA_DIR) + "/written_series";
    createDirectories(folder);
    for (int k = 0; k < 10; ++k)
        writeFile(folder + "/snapshot_" + std::to_string(k) + ".vtp");
    writeFile(folder + "/summary.txt");
    std::ostringstream out;
    printFilesWritten(out, 6);
    const std::string text = out.str();
    EXPECT_NE(text.find("  " + folder + "/snapshot_0.vtp\n  ... (8 more like it)\n  " + folder + "/snapshot_9.vtp\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("  " + folder + "/summary.txt\n"), std::string::npos) << text;
    EXPECT_EQ(text.find("snapshot_5.vtp"), std::string::npos) << text;
}
