// Reload files of format version 2 carry the body's name, dx and domain, and reloadParticles
// refuses a file of another body, spacing or domain; version-1 files, which
// carry none, are read as before.
#include "body_output.h"
#include "box_shape.h"
#include "level_set_shape.h"
#include "particle_output.h"
#include "particle_reload.h"
#include "sph_system.h"

#include <gtest/gtest.h>
#include <filesystem>
#include <memory>
#include <string>

using namespace bodyfit;

namespace
{
std::string dataPath(const std::string &name)
{
    const std::string folder = std::string(BODYFIT_TEST_DATA_DIR) + "/reload_identity";
    std::filesystem::create_directories(folder);
    return folder + "/" + name;
}

/** A block of 4^3 particles at dx in a domain [-1, 1]^3 moved by `offset`. */
struct Block
{
    Block(const std::string &name, Real dx, const Vecd &offset = Vecd::Zero())
        : system(BoundingBox(Vecd::Constant(-1.0) + offset, Vecd::Constant(1.0) + offset), dx),
          body(system, name,
               std::make_shared<LevelSetShape>(
                   std::make_shared<BoxShape>("box", Vecd::Constant(-0.2) + offset, Vecd::Constant(0.2) + offset), dx))
    {
        BaseParticles &particles = body.particles();
        particles.resize(64);
        for (int n = 0; n < 64; ++n)
        {
            particles.positions()[n] = offset + Vecd(n % 4 - 1.5, n / 4 % 4 - 1.5, n / 16 - 1.5) * 0.1;
            particles.volumes()[n] = dx * dx * dx;
        }
    }
    SPHSystem system;
    SPHBody body;
};

std::string reloadError(SPHBody &body, const std::string &path)
{
    try
    {
        reloadParticles(body, path);
    }
    catch (const InputError &error)
    {
        return error.what();
    }
    return "";
}
} // namespace

TEST(ReloadIdentity, FileCarriesTheBodysNameSpacingAndDomain)
{
    const Block block("block", 0.1);
    const std::string path = dataPath("block.reload");
    writeReloadFile(path, block.body.particles(), reloadIdentityOf(block.body));
    BaseParticles read;
    ReloadIdentity identity;
    readReloadFile(path, read, &identity);
    EXPECT_TRUE(identity.known);
    EXPECT_EQ(identity.body_name, "block");
    EXPECT_EQ(identity.dx, 0.1);
    EXPECT_EQ(identity.domain.lower, Vecd::Constant(-1.0));
    EXPECT_EQ(identity.domain.upper, Vecd::Constant(1.0));
    EXPECT_EQ(read.size(), 64u);
    // magic 14, version 4, dimension 4, count 8; name length 4 + "block"; dx and two corners.
    EXPECT_EQ(std::filesystem::file_size(path), 30u + 4u + 5u + 8u * (1 + 2 * Dimensions) + 64u * 8u * (Dimensions + 1));
}

TEST(ReloadIdentity, TheSameBodyReloadsItsParticlesBitForBit)
{
    Block block("block", 0.1);
    const std::string path = dataPath("same.reload");
    writeReloadFile(path, block.body.particles(), reloadIdentityOf(block.body));
    Block again("block", 0.1);
    again.body.particles().resize(0);
    ASSERT_EQ(reloadError(again.body, path), "");
    EXPECT_EQ(again.body.particles().positions(), block.body.particles().positions());
}

TEST(ReloadIdentity, AFileOfAnotherBodySpacingOrDomainIsRefused)
{
    Block block("block", 0.1);
    const std::string path = dataPath("other.reload");
    writeReloadFile(path, block.body.particles(), reloadIdentityOf(block.body));
    // Each of these has every particle of the file inside its domain and shape box.
    Block renamed("plate", 0.1);
    const std::string name = reloadError(renamed.body, path);
    EXPECT_NE(name.find("another body"), std::string::npos) << name;
    EXPECT_NE(name.find("'block'"), std::string::npos) << name;
    Block finer("block", 0.05);
    const std::string spacing = reloadError(finer.body, path);
    EXPECT_NE(spacing.find("dx is 0.1"), std::string::npos) << spacing;
    Block moved("block", 0.1, Vecd(0.01, 0.0, 0.0));
    const std::string domain = reloadError(moved.body, path);
    EXPECT_NE(domain.find("domain"), std::string::npos) << domain;
    EXPECT_EQ(moved.body.particles().size(), 64u); // left as they were
}

TEST(ReloadIdentity, AVersionOneFileIsReadAsBefore)
{
    Block block("block", 0.1);
    const std::string path = dataPath("version1.reload");
    writeReloadFile(path, block.body.particles()); // no identity: version 1
    BaseParticles read;
    ReloadIdentity identity;
    identity.known = true;
    readReloadFile(path, read, &identity);
    EXPECT_FALSE(identity.known);
    EXPECT_EQ(std::filesystem::file_size(path), 30u + 64u * 8u * (Dimensions + 1));
    Block renamed("plate", 0.1);
    EXPECT_EQ(reloadError(renamed.body, path), "");
}

TEST(ReloadIdentity, RefusesVolumesNoParticleHasAndAFileWithoutParticles)
{
    // A particle's volume is within a factor of 100 of dx^3 (relaxation keeps the lattice's).
    const std::string path = dataPath("volumes.reload");
    for (const Real bad : {0.0, -1e-3, 1e300, 1e-9})
    {
        Block written("block", 0.1);
        written.body.particles().volumes()[5] = bad;
        writeReloadFile(path, written.body.particles(), reloadIdentityOf(written.body));
        Block read("block", 0.1);
        const std::string message = reloadError(read.body, path);
        EXPECT_NE(message.find("particle 5 has the volume"), std::string::npos) << bad << ": " << message;
        EXPECT_EQ(read.body.particles().size(), 64u); // left as it was
    }
    Block empty("block", 0.1);
    empty.body.particles().resize(0);
    writeReloadFile(path, empty.body.particles(), reloadIdentityOf(empty.body));
    Block read("block", 0.1);
    EXPECT_NE(reloadError(read.body, path).find("holds no particles"), std::string::npos);
}
