// What the file-format tests share: a fresh folder per test, whole-file reads and writes, the
// bits of a double, for bit-for-bit comparisons, and the message of an InputError.
#pragma once

#include "base_data_type.h"
#include "bodyfit_error.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <utility>

namespace bodyfit_test
{
inline std::uint64_t bitsOf(bodyfit::Real value)
{
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    return bits;
}

/** The message of the InputError that f throws; empty if it throws none. */
inline std::string inputErrorText(const std::function<void()> &f)
{
    try
    {
        f();
    }
    catch (const bodyfit::InputError &error)
    {
        return error.what();
    }
    return "";
}

inline std::string readWholeFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeWholeFile(const std::string &path, const std::string &content)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
}

/** A fixture whose folder_ is <test data>/<suite_folder>/<test name>, emptied before each test. */
class FileTest : public ::testing::Test
{
  protected:
    explicit FileTest(std::string suite_folder) : suite_folder_(std::move(suite_folder)) {}
    void SetUp() override
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        folder_ = std::string(BODYFIT_TEST_DATA_DIR) + "/" + suite_folder_ + "/" + info->name();
        std::filesystem::remove_all(folder_);
        std::filesystem::create_directories(folder_);
    }
    std::string path(const std::string &name) const { return folder_ + "/" + name; }

    std::string folder_;

  private:
    std::string suite_folder_;
};
} // namespace bodyfit_test
