#include "atomic_file.h"
#include "base_particles.h"
#include "bodyfit_error.h"
#include "test_files.h"
#include "particle_output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#ifndef BODYFIT_TEST_DATA_DIR
#error "BODYFIT_TEST_DATA_DIR must name a writable folder for test output"
#endif

using namespace bodyfit;
using namespace bodyfit_test;
namespace fs = std::filesystem;

namespace
{
constexpr std::uint64_t kHeaderBytes = 14 + 4 + 4 + 8;
constexpr std::uint64_t kBytesPerParticle = (Dimensions + 1) * 8;
const char *kAxes[] = {"x", "y", "z"};

std::uint64_t readUint64(const std::string &data, std::size_t at)
{
    std::uint64_t value = 0;
    for (int i = 7; i >= 0; --i)
        value = (value << 8) | static_cast<unsigned char>(data.at(at + i));
    return value;
}

// Values chosen to catch any lossy conversion: decimal fractions, denormals, signed zero, extremes.
std::vector<Real> trickyValues()
{
    return {0.1, 1e-300, -0.0, 0.0, 1.0 / 3.0, -2.5e307, std::numeric_limits<Real>::denorm_min(),
            std::numeric_limits<Real>::max(), std::numeric_limits<Real>::lowest(),
            std::numeric_limits<Real>::min(), std::nextafter(1.0, 2.0), -123456789.123456789};
}

void fillRandom(BaseParticles &particles, std::size_t count, unsigned seed)
{
    particles.resize(count);
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<Real> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-300, 300);
    const std::vector<Real> tricky = trickyValues();
    std::size_t t = 0;
    for (std::size_t i = 0; i < count; ++i)
    {
        for (int d = 0; d < Dimensions; ++d)
            particles.positions()[i][d] =
                (t < tricky.size()) ? tricky[t++] : std::ldexp(mantissa(random), exponent(random));
        particles.volumes()[i] = (t < tricky.size()) ? tricky[t++] : std::ldexp(mantissa(random), exponent(random));
    }
}

class ParticleOutputTest : public FileTest
{
  protected:
    ParticleOutputTest() : FileTest("particle_output") {}
    std::string file(const std::string &name) const { return path(name); }

    // Writes a valid reload file and hands back its bytes for tests to corrupt.
    std::string validReloadBytes(std::size_t count)
    {
        BaseParticles particles;
        fillRandom(particles, count, 7);
        writeReloadFile(file("valid.reload"), particles);
        return readWholeFile(file("valid.reload"));
    }

    std::string readErrorMessage(const std::string &path)
    {
        BaseParticles particles;
        try
        {
            readReloadFile(path, particles);
        }
        catch (const InputError &error)
        {
            return error.what();
        }
        ADD_FAILURE() << "reading '" << path << "' did not throw InputError";
        return "";
    }
};
} // namespace

TEST_F(ParticleOutputTest, ReloadRoundTripIsBitForBit)
{
    BaseParticles written;
    fillRandom(written, 1000, 42);
    const std::string path = file("particles.reload");
    writeReloadFile(path, written);
    EXPECT_EQ(fs::file_size(path), kHeaderBytes + 1000 * kBytesPerParticle);
    EXPECT_EQ(readWholeFile(path).substr(0, 14), "BODYFIT-RELOAD");

    // A reader with other variables and another size must follow the file's particle count.
    BaseParticles read;
    auto &density = read.registerVariable<Real>("Density", 1000.0);
    read.resize(3);
    readReloadFile(path, read);
    ASSERT_EQ(read.size(), 1000u);
    ASSERT_EQ(density.size(), 1000u);
    for (std::size_t i = 0; i < 1000; ++i)
    {
        for (int d = 0; d < Dimensions; ++d)
            ASSERT_EQ(bitsOf(read.positions()[i][d]), bitsOf(written.positions()[i][d])) << "particle " << i;
        ASSERT_EQ(bitsOf(read.volumes()[i]), bitsOf(written.volumes()[i])) << "particle " << i;
    }
    // The third tricky value, -0.0, is particle 0's z in 3-D and its volume in 2-D.
    const Real negative_zero = Dimensions == 3 ? read.positions()[0][Dimensions - 1] : read.volumes()[0];
    EXPECT_TRUE(negative_zero == 0.0 && std::signbit(negative_zero));
}

TEST_F(ParticleOutputTest, ReloadRoundTripOfNoParticles)
{
    BaseParticles written;
    const std::string path = file("empty.reload");
    writeReloadFile(path, written);
    EXPECT_EQ(fs::file_size(path), kHeaderBytes);
    BaseParticles read;
    read.resize(5);
    readReloadFile(path, read);
    EXPECT_EQ(read.size(), 0u);
}

TEST_F(ParticleOutputTest, ReadingMissingReloadFileNamesIt)
{
    const std::string path = file("no_such.reload");
    const std::string message = readErrorMessage(path);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(ParticleOutputTest, ReadingFileWithWrongMagicThrows)
{
    std::string bytes = validReloadBytes(4);
    bytes.replace(0, 7, "NOTBODY");
    writeWholeFile(file("bad_magic.reload"), bytes);
    const std::string message = readErrorMessage(file("bad_magic.reload"));
    EXPECT_NE(message.find("not a bodyfit reload file"), std::string::npos) << message;
    EXPECT_NE(message.find("bad_magic.reload"), std::string::npos) << message;

    writeWholeFile(file("text.reload"), "x,y,z,volume\n");
    EXPECT_NE(readErrorMessage(file("text.reload")).find("not a bodyfit reload file"), std::string::npos);
}

TEST_F(ParticleOutputTest, ReadingEmptyOrShortHeaderThrows)
{
    writeWholeFile(file("empty.reload"), "");
    EXPECT_NE(readErrorMessage(file("empty.reload")).find("empty"), std::string::npos);

    writeWholeFile(file("short.reload"), validReloadBytes(4).substr(0, 20));
    const std::string message = readErrorMessage(file("short.reload"));
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    EXPECT_NE(message.find("found 20 bytes"), std::string::npos) << message;
}

TEST_F(ParticleOutputTest, ReadingTruncatedReloadFileSaysExpectedAndActualBytes)
{
    const std::string bytes = validReloadBytes(10);
    const std::uint64_t expected = kHeaderBytes + 10 * kBytesPerParticle;
    ASSERT_EQ(bytes.size(), expected);
    writeWholeFile(file("truncated.reload"), bytes.substr(0, bytes.size() - 5));
    const std::string message = readErrorMessage(file("truncated.reload"));
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    EXPECT_NE(message.find("expected " + std::to_string(expected) + " bytes"), std::string::npos) << message;
    EXPECT_NE(message.find("found " + std::to_string(expected - 5) + " bytes"), std::string::npos) << message;

    writeWholeFile(file("trailing.reload"), bytes + "junk");
    const std::string trailing = readErrorMessage(file("trailing.reload"));
    EXPECT_NE(trailing.find("trailing data"), std::string::npos) << trailing;
    EXPECT_NE(trailing.find("found " + std::to_string(expected + 4) + " bytes"), std::string::npos) << trailing;
}

TEST_F(ParticleOutputTest, ReadingOtherDimensionOrVersionThrows)
{
    std::string bytes = validReloadBytes(3);
    std::string other_dimension = bytes;
    other_dimension[18] = static_cast<char>(Dimensions == 3 ? 2 : 3);
    writeWholeFile(file("dimension.reload"), other_dimension);
    const std::string message = readErrorMessage(file("dimension.reload"));
    EXPECT_NE(message.find(std::to_string(Dimensions == 3 ? 2 : 3) + "-D particles"), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(Dimensions) + "-D build"), std::string::npos) << message;

    std::string other_version = bytes;
    other_version[14] = 9;
    writeWholeFile(file("version.reload"), other_version);
    EXPECT_NE(readErrorMessage(file("version.reload")).find("format version 9"), std::string::npos);
}

TEST_F(ParticleOutputTest, ReadingAbsurdParticleCountThrows)
{
    std::string bytes = validReloadBytes(3);
    for (int i = 0; i < 8; ++i)
        bytes[22 + i] = static_cast<char>(0xff);
    writeWholeFile(file("count.reload"), bytes);
    const std::string message = readErrorMessage(file("count.reload"));
    EXPECT_NE(message.find("corrupt"), std::string::npos) << message;
}

TEST_F(ParticleOutputTest, ReadingNanOrInfThrowsAndLeavesParticlesUnchanged)
{
    const Real bad_values[] = {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity(),
                               -std::numeric_limits<Real>::infinity()};
    for (Real bad : bad_values)
    {
        BaseParticles written;
        fillRandom(written, 5, 3);
        written.positions()[2][1] = bad;
        writeReloadFile(file("bad_position.reload"), written);

        BaseParticles read;
        read.resize(2);
        read.volumes()[0] = 7.0;
        try
        {
            readReloadFile(file("bad_position.reload"), read);
            ADD_FAILURE() << "no InputError for " << bad;
        }
        catch (const InputError &error)
        {
            const std::string message = error.what();
            EXPECT_NE(message.find(std::isnan(bad) ? "NaN" : "infinite"), std::string::npos) << message;
            EXPECT_NE(message.find("particle 2"), std::string::npos) << message;
            EXPECT_NE(message.find("position y"), std::string::npos) << message;
        }
        EXPECT_EQ(read.size(), 2u);
        EXPECT_EQ(read.volumes()[0], 7.0);
    }

    BaseParticles written;
    fillRandom(written, 5, 3);
    written.volumes()[4] = std::numeric_limits<Real>::quiet_NaN();
    writeReloadFile(file("bad_volume.reload"), written);
    const std::string message = readErrorMessage(file("bad_volume.reload"));
    EXPECT_NE(message.find("particle 4 has a NaN volume"), std::string::npos) << message;
}

TEST_F(ParticleOutputTest, CsvHeaderRowsAndValuesRoundTrip)
{
    BaseParticles particles;
    auto &density = particles.registerVariable<Real>("Density", 0.0);
    auto &velocity = particles.registerVariable<Vecd>("Velocity", Vecd::Zero());
    fillRandom(particles, 50, 11);
    for (std::size_t i = 0; i < 50; ++i)
    {
        density[i] = 1000.0 + 0.1 * static_cast<Real>(i);
        velocity[i] = particles.positions()[i] * 0.3;
    }
    const std::string path = file("particles.csv");
    writeParticlesCsv(path, particles);

    std::string expected_header;
    for (int d = 0; d < Dimensions; ++d)
        expected_header += std::string(kAxes[d]) + ",";
    expected_header += "volume,Density";
    for (int d = 0; d < Dimensions; ++d)
        expected_header += std::string(",Velocity_") + kAxes[d];

    std::ifstream in(path);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind(Dimensions == 3 ? "x,y,z,volume" : "x,y,volume", 0), 0u) << line;
    EXPECT_EQ(line, expected_header);

    std::size_t rows = 0;
    const std::size_t columns = 2 * Dimensions + 2;
    while (std::getline(in, line))
    {
        ASSERT_LT(rows, particles.size());
        std::vector<Real> values;
        std::stringstream fields(line);
        std::string field;
        while (std::getline(fields, field, ','))
            values.push_back(std::strtod(field.c_str(), nullptr));
        ASSERT_EQ(values.size(), columns) << line;
        std::size_t c = 0;
        for (int d = 0; d < Dimensions; ++d)
            EXPECT_EQ(bitsOf(values[c++]), bitsOf(particles.positions()[rows][d])) << line;
        EXPECT_EQ(bitsOf(values[c++]), bitsOf(particles.volumes()[rows])) << line;
        EXPECT_EQ(bitsOf(values[c++]), bitsOf(density[rows])) << line;
        for (int d = 0; d < Dimensions; ++d)
            EXPECT_EQ(bitsOf(values[c++]), bitsOf(velocity[rows][d])) << line;
        ++rows;
    }
    EXPECT_EQ(rows, particles.size());
}

TEST_F(ParticleOutputTest, VtpDeclaresPointsAndAppendedBlocksAreConsistent)
{
    BaseParticles particles;
    particles.registerVariable<Real>("Density", 1.0);
    particles.registerVariable<Vecd>("Velocity", Vecd::Ones());
    const std::size_t n = 17;
    fillRandom(particles, n, 5);
    const std::string path = file("particles.vtp");
    writeParticlesVtp(path, particles);
    const std::string content = readWholeFile(path);

    EXPECT_NE(content.find("NumberOfPoints=\"17\""), std::string::npos);
    EXPECT_NE(content.find("NumberOfVerts=\"17\""), std::string::npos);
    EXPECT_NE(content.find("header_type=\"UInt64\""), std::string::npos);
    EXPECT_NE(content.find("Name=\"connectivity\""), std::string::npos);
    EXPECT_NE(content.find("Name=\"offsets\""), std::string::npos);
    EXPECT_NE(content.find("Name=\"Volume\""), std::string::npos);
    EXPECT_NE(content.find("Name=\"Density\""), std::string::npos);
    EXPECT_NE(content.find("Name=\"Velocity\""), std::string::npos);

    const std::string opening = "<AppendedData encoding=\"raw\">";
    const std::string closing = "\n  </AppendedData>\n</VTKFile>\n";
    const std::size_t start = content.find('_', content.find(opening)) + 1;
    ASSERT_GT(content.size(), closing.size());
    ASSERT_EQ(content.compare(content.size() - closing.size(), closing.size(), closing), 0);
    const std::size_t end = content.size() - closing.size();

    // Volume, Density, connectivity, offsets: 1 value per point; Velocity and points: 3.
    const std::uint64_t expected_total = 6 * 8 + n * 8 * (1 + 1 + 3 + 3 + 1 + 1);
    EXPECT_EQ(end - start, expected_total);

    // Each declared offset must land on a block header whose byte count leads to the next block.
    std::vector<std::uint64_t> offsets;
    const std::string xml = content.substr(0, start);
    const std::regex offset_pattern("offset=\"([0-9]+)\"");
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), offset_pattern); it != std::sregex_iterator(); ++it)
        offsets.push_back(std::stoull((*it)[1].str()));
    ASSERT_EQ(offsets.size(), 6u);
    std::uint64_t position = 0;
    for (std::uint64_t offset : offsets)
    {
        EXPECT_EQ(offset, position);
        position += 8 + readUint64(content, start + position);
    }
    EXPECT_EQ(position, expected_total);
}

TEST_F(ParticleOutputTest, VtpOfNoParticlesIsWellFormed)
{
    BaseParticles particles;
    writeParticlesVtp(file("empty.vtp"), particles);
    const std::string content = readWholeFile(file("empty.vtp"));
    EXPECT_NE(content.find("NumberOfPoints=\"0\""), std::string::npos);
}

TEST_F(ParticleOutputTest, WritesLeaveNoTemporaryFiles)
{
    BaseParticles particles;
    fillRandom(particles, 20, 1);
    writeParticlesVtp(file("p.vtp"), particles);
    writeParticlesCsv(file("p.csv"), particles);
    writeReloadFile(file("p.reload"), particles);
    writeReloadFile(file("p.reload"), particles); // overwriting an existing file too
    std::size_t files = 0;
    for (const auto &entry : fs::directory_iterator(folder_))
    {
        ++files;
        EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
    }
    EXPECT_EQ(files, 3u);
}

TEST_F(ParticleOutputTest, WritingIntoMissingFolderThrowsAndLeavesNoFile)
{
    BaseParticles particles;
    fillRandom(particles, 4, 2);
    const std::string missing = file("no_such_folder");
    EXPECT_THROW(writeParticlesVtp(missing + "/p.vtp", particles), InputError);
    EXPECT_THROW(writeParticlesCsv(missing + "/p.csv", particles), InputError);
    EXPECT_THROW(writeReloadFile(missing + "/p.reload", particles), InputError);
    EXPECT_FALSE(fs::exists(missing));
    EXPECT_TRUE(fs::is_empty(folder_));
}
