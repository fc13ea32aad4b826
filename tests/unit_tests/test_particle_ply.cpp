#include "base_particles.h"
#include "bodyfit_error.h"
#include "test_files.h"
#include "particle_ply.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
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
Real realAt(const std::string &data, std::size_t at)
{
    std::uint64_t bits = 0;
    for (int i = 7; i >= 0; --i)
        bits = (bits << 8) | static_cast<unsigned char>(data.at(at + i));
    Real value;
    std::memcpy(&value, &bits, sizeof(value));
    return value;
}

class ParticlePlyTest : public FileTest
{
  protected:
    ParticlePlyTest() : FileTest("particle_ply") {}
};

const std::string kHeaderStart = "ply\nformat binary_little_endian 1.0\n";
} // namespace

TEST_F(ParticlePlyTest, HeaderSizeAndValuesRoundTrip)
{
    BaseParticles particles;
    auto &phi = particles.registerVariable<Real>("Phi", 0.0);
    particles.registerVariable<Vecd>("Normal", Vecd::Zero()); // vectors are not written
    auto &odd = particles.registerVariable<Real>("odd name", 0.0);
    const std::size_t n = 5;
    particles.resize(n);
    const std::vector<Real> tricky = {0.1, -0.0, 1e-300, std::numeric_limits<Real>::denorm_min(),
                                      std::numeric_limits<Real>::max(), 1.0 / 3.0, -2.5e307};
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int d = 0; d < Dimensions; ++d)
            particles.positions()[i][d] = tricky[(i + d) % tricky.size()] + Real(i);
        particles.volumes()[i] = 0.125 * (i + 1);
        phi[i] = -Real(i) / 7.0;
        odd[i] = tricky[i];
    }
    const std::string file = path("p.ply");
    writeParticlesPly(file, particles);

    const std::string data = readWholeFile(file);
    const std::string expected_header = kHeaderStart +
                                        "comment bodyfit particles: position, volume and the Real particle variables\n"
                                        "element vertex 5\n"
                                        "property double x\n"
                                        "property double y\n"
                                        "property double z\n"
                                        "property double volume\n"
                                        "property double Phi\n"
                                        "property double odd_name\n"
                                        "end_header\n";
    ASSERT_GE(data.size(), expected_header.size());
    EXPECT_EQ(data.substr(0, expected_header.size()), expected_header);
    const std::size_t properties = 6;
    ASSERT_EQ(data.size(), expected_header.size() + n * properties * 8);

    std::size_t at = expected_header.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int d = 0; d < 3; ++d, at += 8)
        {
            const Real expected = d < Dimensions ? particles.positions()[i][d] : Real(0);
            EXPECT_EQ(bitsOf(realAt(data, at)), bitsOf(expected)) << "particle " << i << " axis " << d;
        }
        EXPECT_EQ(bitsOf(realAt(data, at)), bitsOf(particles.volumes()[i]));
        at += 8;
        EXPECT_EQ(bitsOf(realAt(data, at)), bitsOf(phi[i]));
        at += 8;
        EXPECT_EQ(bitsOf(realAt(data, at)), bitsOf(odd[i]));
        at += 8;
    }
    EXPECT_EQ(at, data.size());
    // No temporary file is left beside the target.
    std::size_t files = 0;
    for (const auto &entry : fs::directory_iterator(folder_))
        files += entry.is_regular_file();
    EXPECT_EQ(files, 1u);
}

TEST_F(ParticlePlyTest, NoParticlesGiveHeaderOnly)
{
    BaseParticles particles;
    const std::string file = path("empty.ply");
    writeParticlesPly(file, particles);
    const std::string data = readWholeFile(file);
    EXPECT_EQ(data.rfind(kHeaderStart, 0), 0u);
    EXPECT_NE(data.find("element vertex 0\n"), std::string::npos);
    const std::string end = "end_header\n";
    ASSERT_GE(data.size(), end.size());
    EXPECT_EQ(data.substr(data.size() - end.size()), end);
}

TEST_F(ParticlePlyTest, ClashingNamesAreMadeUnique)
{
    BaseParticles particles;
    particles.registerVariable<Real>("a b", 1.0);
    particles.registerVariable<Real>("a_b", 2.0);
    particles.registerVariable<Real>("x", 3.0);
    particles.resize(1);
    const std::string file = path("names.ply");
    writeParticlesPly(file, particles);
    const std::string data = readWholeFile(file);
    EXPECT_NE(data.find("property double a_b\nproperty double a_b_1\nproperty double x_1\nend_header\n"),
              std::string::npos);
    const std::string header_end = "end_header\n";
    const std::size_t body = data.find(header_end) + header_end.size();
    ASSERT_EQ(data.size(), body + 7 * 8);
    EXPECT_EQ(realAt(data, body + 4 * 8), 1.0);
    EXPECT_EQ(realAt(data, body + 5 * 8), 2.0);
    EXPECT_EQ(realAt(data, body + 6 * 8), 3.0);
}

TEST_F(ParticlePlyTest, UnwritableFolderThrowsAndLeavesNothing)
{
    BaseParticles particles;
    particles.resize(3);
    const std::string file = path("missing_folder/p.ply");
    EXPECT_THROW(writeParticlesPly(file, particles), InputError);
    EXPECT_FALSE(fs::exists(file));
}
