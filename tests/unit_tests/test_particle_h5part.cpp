#include "base_particles.h"
#include "bodyfit_error.h"
#include "test_files.h"
#include "particle_h5part.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#ifndef BODYFIT_TEST_DATA_DIR
#error "BODYFIT_TEST_DATA_DIR must name a writable folder for test output"
#endif

using namespace bodyfit;
using namespace bodyfit_test;
namespace fs = std::filesystem;

namespace
{
std::vector<std::string> folderEntries(const std::string &folder)
{
    std::vector<std::string> names;
    for (const auto &entry : fs::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    return names;
}

// Values whose bits a decimal or float32 round trip would change.
const std::vector<Real> kTricky = {0.1, -0.0, 1e-300, std::numeric_limits<Real>::denorm_min(),
                                   std::numeric_limits<Real>::max(), 1.0 / 3.0, -2.5e307};

struct Sample
{
    BaseParticles particles;
    ParticleVariable<Real> *pressure;
    ParticleVariable<Vecd> *velocity;
    ParticleVariable<int> *tag;
};

// Position, Volume, a Real, a Vecd, an int and a Matd (which no particle file writes).
void fillSample(Sample &s, std::size_t n)
{
    s.pressure = &s.particles.registerVariable<Real>("Pressure", 0.0);
    s.velocity = &s.particles.registerVariable<Vecd>("Velocity", Vecd::Zero());
    s.tag = &s.particles.registerVariable<int>("Tag", 0);
    s.particles.registerVariable<Matd>("Stress", Matd::Identity());
    s.particles.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int d = 0; d < Dimensions; ++d)
        {
            s.particles.positions()[i][d] = kTricky[(i + d) % kTricky.size()] + Real(i);
            (*s.velocity)[i][d] = -kTricky[(i + 2 * d + 1) % kTricky.size()];
        }
        s.particles.volumes()[i] = 0.125 * Real(i + 1) / 3.0;
        (*s.pressure)[i] = kTricky[i % kTricky.size()];
        (*s.tag)[i] = i % 2 ? -static_cast<int>(i) * 1000003 : std::numeric_limits<int>::max() - static_cast<int>(i);
    }
}

// Independent reading with the HDF5 C API, not through the code under test.
class Hdf5File
{
  public:
    explicit Hdf5File(const std::string &path) : id_(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
    ~Hdf5File()
    {
        if (id_ >= 0)
            H5Fclose(id_);
    }
    hid_t id() const { return id_; }

  private:
    hid_t id_;
};

herr_t collectName(hid_t, const char *name, const H5L_info_t *, void *names)
{
    static_cast<std::vector<std::string> *>(names)->push_back(name);
    return 0;
}

// A 1-D dataset's length and file type class/size, and its values converted to memory_type.
template <typename Value>
std::vector<Value> readDataset(hid_t group, const std::string &name, hid_t memory_type, H5T_class_t expected_class,
                               std::size_t expected_size)
{
    const hid_t dataset = H5Dopen2(group, name.c_str(), H5P_DEFAULT);
    EXPECT_GE(dataset, 0) << name;
    if (dataset < 0)
        return {};
    const hid_t space = H5Dget_space(dataset);
    const hid_t type = H5Dget_type(dataset);
    EXPECT_EQ(H5Sget_simple_extent_ndims(space), 1) << name;
    hsize_t count = 0;
    H5Sget_simple_extent_dims(space, &count, nullptr);
    EXPECT_EQ(H5Tget_class(type), expected_class) << name;
    EXPECT_EQ(H5Tget_size(type), expected_size) << name;
    EXPECT_EQ(H5Tget_order(type), H5T_ORDER_LE) << name;
    std::vector<Value> values(count);
    if (count > 0)
        EXPECT_GE(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << name;
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(dataset);
    return values;
}

std::vector<double> readReals(hid_t group, const std::string &name)
{
    return readDataset<double>(group, name, H5T_NATIVE_DOUBLE, H5T_FLOAT, 8);
}

// An HDF5 file made with the C API: group `group_name` with 1-D float64 datasets of the given
// lengths, values 1.5; datasets longer than 1000 are left unwritten (HDF5 then reads fill values),
// in chunks if `chunked`.
void writeRawHdf5(const std::string &path, const std::string &group_name,
                  const std::vector<std::pair<std::string, std::size_t>> &datasets, bool chunked = false)
{
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t group = H5Gcreate2(file, group_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(group, 0);
    for (const auto &[name, count] : datasets)
    {
        const hsize_t dims[1] = {count};
        const hsize_t chunk[1] = {1024};
        const hid_t space = H5Screate_simple(1, dims, nullptr);
        const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
        if (chunked)
            H5Pset_chunk(properties, 1, chunk);
        const hid_t dataset = H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, properties, H5P_DEFAULT);
        ASSERT_GE(dataset, 0);
        if (count > 0 && count <= 1000)
        {
            const std::vector<double> values(count, 1.5);
            H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
        }
        H5Dclose(dataset);
        H5Pclose(properties);
        H5Sclose(space);
    }
    H5Gclose(group);
    H5Fclose(file);
}

class ParticleH5PartTest : public FileTest
{
  protected:
    ParticleH5PartTest() : FileTest("particle_h5part") {}
    void TearDown() override
    {
        std::error_code error; // a locked folder left writable again, so that it can be removed
        fs::permissions(path("locked"), fs::perms::owner_all, fs::perm_options::add, error);
    }
    // Reading `file` throws InputError naming it and containing `word`, prints nothing on stderr
    // (no HDF5 error stack) and leaves the particles as they were.
    void expectReadError(const std::string &file, const std::string &word)
    {
        Sample target;
        fillSample(target, 2);
        const std::uint64_t before = bitsOf(target.particles.positions()[1][0]);
        ::testing::internal::CaptureStderr();
        std::string message;
        try
        {
            readParticlesH5Part(file, target.particles);
        }
        catch (const InputError &error)
        {
            message = error.what();
        }
        const std::string printed = ::testing::internal::GetCapturedStderr();
        EXPECT_NE(message.find("'" + file + "'"), std::string::npos) << "message: " << message;
        EXPECT_NE(message.find(word), std::string::npos) << "message: " << message;
        EXPECT_EQ(printed, "");
        EXPECT_EQ(target.particles.size(), 2u);
        EXPECT_EQ(bitsOf(target.particles.positions()[1][0]), before);
    }
};
} // namespace

TEST_F(ParticleH5PartTest, LayoutReadWithTheHdf5CApi)
{
    Sample s;
    const std::size_t n = 7;
    fillSample(s, n);
    const std::string file = path("p.h5part");
    writeParticlesH5Part(file, s.particles, 2.5);
    EXPECT_EQ(folderEntries(folder_), std::vector<std::string>{"p.h5part"}); // no temporary file left

    Hdf5File h5(file);
    ASSERT_GE(h5.id(), 0);
    // Root attribute "Origin", a string.
    {
        const hid_t attribute = H5Aopen(h5.id(), "Origin", H5P_DEFAULT);
        ASSERT_GE(attribute, 0);
        const hid_t type = H5Aget_type(attribute);
        EXPECT_EQ(H5Tget_class(type), H5T_STRING);
        std::string text(H5Tget_size(type), '\0');
        EXPECT_GE(H5Aread(attribute, type, text.data()), 0);
        EXPECT_EQ(std::string(text.c_str()), "bodyfit");
        H5Tclose(type);
        H5Aclose(attribute);
    }
    // Exactly one object at the root: the step group, with its TimeValue.
    H5G_info_t root_info;
    ASSERT_GE(H5Gget_info(h5.id(), &root_info), 0);
    EXPECT_EQ(root_info.nlinks, 1u);
    const hid_t group = H5Gopen2(h5.id(), "Step#0", H5P_DEFAULT);
    ASSERT_GE(group, 0);
    {
        const hid_t attribute = H5Aopen(group, "TimeValue", H5P_DEFAULT);
        ASSERT_GE(attribute, 0);
        const hid_t type = H5Aget_type(attribute);
        EXPECT_EQ(H5Tget_class(type), H5T_FLOAT);
        EXPECT_EQ(H5Tget_size(type), 8u);
        double time = 0.0;
        EXPECT_GE(H5Aread(attribute, H5T_NATIVE_DOUBLE, &time), 0);
        EXPECT_EQ(time, 2.5);
        H5Tclose(type);
        H5Aclose(attribute);
    }

    // The datasets in creation order: positions, Volume, Reals, Vecd components, ints; no Matd.
    std::vector<std::string> names;
    ASSERT_GE(H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, collectName, &names), 0);
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "Volume", "Pressure", "Velocity_x", "Velocity_y",
                                               "Velocity_z", "Tag"}));

    const char *axes[] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d)
    {
        const std::vector<double> position = readReals(group, axes[d]);
        const std::vector<double> velocity = readReals(group, std::string("Velocity_") + axes[d]);
        ASSERT_EQ(position.size(), n);
        ASSERT_EQ(velocity.size(), n);
        for (std::size_t i = 0; i < n; ++i)
        {
            EXPECT_EQ(bitsOf(position[i]), bitsOf(d < Dimensions ? s.particles.positions()[i][d] : 0.0)) << i;
            EXPECT_EQ(bitsOf(velocity[i]), bitsOf(d < Dimensions ? (*s.velocity)[i][d] : 0.0)) << i;
        }
    }
    const std::vector<double> volume = readReals(group, "Volume");
    const std::vector<double> pressure = readReals(group, "Pressure");
    const std::vector<int> tag = readDataset<int>(group, "Tag", H5T_NATIVE_INT, H5T_INTEGER, 4);
    ASSERT_EQ(volume.size(), n);
    ASSERT_EQ(pressure.size(), n);
    ASSERT_EQ(tag.size(), n);
    for (std::size_t i = 0; i < n; ++i)
    {
        EXPECT_EQ(bitsOf(volume[i]), bitsOf(s.particles.volumes()[i]));
        EXPECT_EQ(bitsOf(pressure[i]), bitsOf((*s.pressure)[i]));
        EXPECT_EQ(tag[i], (*s.tag)[i]);
    }
    H5Gclose(group);
}

TEST_F(ParticleH5PartTest, ReaderGivesEveryVariableBackBitForBit)
{
    Sample s;
    const std::size_t n = 9;
    fillSample(s, n);
    const std::string file = path("p.h5part");
    writeParticlesH5Part(file, s.particles, -0.75);

    // The column reader: names in the order written, values and time.
    const H5PartStep step = readH5PartStep(file);
    EXPECT_EQ(step.particles, n);
    EXPECT_TRUE(step.has_time);
    EXPECT_EQ(step.time, -0.75);
    std::vector<std::string> names;
    for (const H5PartColumn &column : step.columns)
        names.push_back(column.name);
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "Volume", "Pressure", "Velocity_x", "Velocity_y",
                                               "Velocity_z", "Tag"}));
    ASSERT_NE(step.find("Tag"), nullptr);
    EXPECT_TRUE(step.find("Tag")->is_integer);
    EXPECT_FALSE(step.find("x")->is_integer);
    EXPECT_EQ(step.find("Stress"), nullptr);

    // Into particles with the same variables registered (other values beforehand).
    Sample r;
    fillSample(r, 3);
    readParticlesH5Part(file, r.particles);
    ASSERT_EQ(r.particles.size(), n);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int d = 0; d < Dimensions; ++d)
        {
            EXPECT_EQ(bitsOf(r.particles.positions()[i][d]), bitsOf(s.particles.positions()[i][d])) << i;
            EXPECT_EQ(bitsOf((*r.velocity)[i][d]), bitsOf((*s.velocity)[i][d])) << i;
        }
        EXPECT_EQ(bitsOf(r.particles.volumes()[i]), bitsOf(s.particles.volumes()[i])) << i;
        EXPECT_EQ(bitsOf((*r.pressure)[i]), bitsOf((*s.pressure)[i])) << i;
        EXPECT_EQ((*r.tag)[i], (*s.tag)[i]) << i;
    }

    // Plain particles: positions and volumes; the file's other datasets are not registered.
    BaseParticles plain;
    readParticlesH5Part(file, plain);
    ASSERT_EQ(plain.size(), n);
    EXPECT_EQ(plain.realVariableNames(), std::vector<std::string>{"Volume"});
    EXPECT_EQ(bitsOf(plain.positions()[n - 1][2]), bitsOf(s.particles.positions()[n - 1][2]));
    EXPECT_EQ(bitsOf(plain.volumes()[n - 1]), bitsOf(s.particles.volumes()[n - 1]));
}

TEST_F(ParticleH5PartTest, OutputVariablesChooseTheDatasets)
{
    Sample s;
    fillSample(s, 4);
    s.particles.addOutputVariable("Velocity");
    const std::string file = path("p.h5part");
    writeParticlesH5Part(file, s.particles);
    const H5PartStep step = readH5PartStep(file);
    std::vector<std::string> names;
    for (const H5PartColumn &column : step.columns)
        names.push_back(column.name);
    // Positions and Volume always (the file must reload); Pressure and Tag were not chosen.
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "Volume", "Velocity_x", "Velocity_y", "Velocity_z"}));
    EXPECT_EQ(step.time, 0.0);
}

TEST_F(ParticleH5PartTest, NamesWithSlashesOrClashesAreMadeUnique)
{
    BaseParticles particles;
    particles.registerVariable<Real>("a/b", 1.0);
    particles.registerVariable<Real>("a_b", 2.0);
    particles.registerVariable<Real>("x", 3.0);
    particles.resize(2);
    const std::string file = path("names.h5part");
    writeParticlesH5Part(file, particles);
    const H5PartStep step = readH5PartStep(file);
    ASSERT_EQ(step.columns.size(), 7u);
    EXPECT_EQ(step.columns[4].name, "a_b");
    EXPECT_EQ(step.columns[5].name, "a_b_1");
    EXPECT_EQ(step.columns[6].name, "x_1");
    EXPECT_EQ(step.columns[4].reals, (std::vector<double>{1.0, 1.0}));
    EXPECT_EQ(step.columns[5].reals, (std::vector<double>{2.0, 2.0}));
    EXPECT_EQ(step.columns[6].reals, (std::vector<double>{3.0, 3.0}));
}

TEST_F(ParticleH5PartTest, NoParticlesRoundTrip)
{
    BaseParticles particles;
    const std::string file = path("empty.h5part");
    writeParticlesH5Part(file, particles);
    Hdf5File h5(file);
    ASSERT_GE(h5.id(), 0);
    const hid_t group = H5Gopen2(h5.id(), "Step#0", H5P_DEFAULT);
    ASSERT_GE(group, 0);
    EXPECT_TRUE(readReals(group, "x").empty());
    EXPECT_TRUE(readReals(group, "Volume").empty());
    H5Gclose(group);

    Sample target;
    fillSample(target, 3);
    readParticlesH5Part(file, target.particles);
    EXPECT_EQ(target.particles.size(), 0u);
}

TEST_F(ParticleH5PartTest, BadFilesGiveInputErrorsNamingThem)
{
    Sample s;
    fillSample(s, 50);
    const std::string good = path("good.h5part");
    writeParticlesH5Part(good, s.particles);
    const std::string data = readWholeFile(good);
    ASSERT_GT(data.size(), 2000u);

    expectReadError(path("missing.h5part"), "does not exist");
    writeWholeFile(path("empty.h5part"), "");
    expectReadError(path("empty.h5part"), "empty");
    std::mt19937 random(7);
    std::string garbage(4096, '\0');
    for (char &c : garbage)
        c = static_cast<char>(random());
    writeWholeFile(path("garbage.h5part"), garbage);
    expectReadError(path("garbage.h5part"), "not an HDF5 file");
    writeWholeFile(path("text.h5part"), "x,y,z,volume\n1,2,3,4\n");
    expectReadError(path("text.h5part"), "not an HDF5 file");
    // Cut after the signature: the superblock records the full size.
    writeWholeFile(path("truncated.h5part"), data.substr(0, data.size() / 2));
    expectReadError(path("truncated.h5part"), "truncated");
    writeWholeFile(path("header_only.h5part"), data.substr(0, 100));
    expectReadError(path("header_only.h5part"), "truncated");
    // The superblock's version bytes destroyed.
    std::string corrupt = data;
    for (std::size_t i = 8; i < 16; ++i)
        corrupt[i] = static_cast<char>(0xee);
    writeWholeFile(path("corrupt.h5part"), corrupt);
    expectReadError(path("corrupt.h5part"), "corrupt");
    expectReadError(folder_, "not a regular file");

    // HDF5 files that are not H5Part particle files.
    writeRawHdf5(path("no_step.h5"), "Data", {{"x", 3}});
    expectReadError(path("no_step.h5"), "no group 'Step#0'");
    writeRawHdf5(path("lengths.h5part"), "Step#0", {{"x", 3}, {"y", 4}});
    expectReadError(path("lengths.h5part"), "has 4 values but 'Step#0/x' has 3");
    writeRawHdf5(path("no_volume.h5part"), "Step#0", {{"x", 3}, {"y", 3}, {"z", 3}});
    expectReadError(path("no_volume.h5part"), "no dataset 'Step#0/Volume'");
    writeRawHdf5(path("no_z.h5part"), "Step#0", {{"x", 3}, {"y", 3}, {"Volume", 3}});
    expectReadError(path("no_z.h5part"), "no dataset 'Step#0/z'");

    // Lengths no memory holds are refused before anything is allocated: stored in the file
    // (contiguous), they cannot exceed it; in chunks (compressible), the memory available bounds them.
    writeRawHdf5(path("huge.h5part"), "Step#0", {{"x", std::size_t(1) << 40}});
    expectReadError(path("huge.h5part"), "declares 1099511627776 values of 8 bytes, more than the file's");
    writeRawHdf5(path("huge_chunked.h5part"), "Step#0", {{"x", std::size_t(1) << 50}}, true);
    expectReadError(path("huge_chunked.h5part"), "of memory is available");

    // A NaN position is refused, as by the reload reader.
    s.particles.positions()[17][1] = std::numeric_limits<Real>::quiet_NaN();
    writeParticlesH5Part(path("nan.h5part"), s.particles);
    expectReadError(path("nan.h5part"), "particle 17 has a NaN position y");
}

TEST_F(ParticleH5PartTest, ABitFlippedInTheDataIsRefusedByItsChecksum)
{
    Sample s;
    fillSample(s, 50);
    const std::string good = path("good.h5part");
    writeParticlesH5Part(good, s.particles);
    const std::string data = readWholeFile(good);
    // The bytes of particle 20's volume, as float64 in the file: flip one bit of them.
    const double volume = s.particles.volumes()[20];
    const std::string bytes(reinterpret_cast<const char *>(&volume), sizeof(volume));
    const std::size_t at = data.find(bytes);
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(data.find(bytes, at + 1), std::string::npos); // the only copy: it is the dataset's
    std::string flipped = data;
    flipped[at + 3] = static_cast<char>(flipped[at + 3] ^ 0x10);
    writeWholeFile(path("flipped.h5part"), flipped);
    expectReadError(path("flipped.h5part"), "checksum");
    // Every dataset is chunked with Fletcher-32: HDF5 checks it on every read, ParaView's and
    // h5py's included.
    Hdf5File h5(good);
    const hid_t dataset = H5Dopen2(h5.id(), "Step#0/Volume", H5P_DEFAULT);
    ASSERT_GE(dataset, 0);
    const hid_t properties = H5Dget_create_plist(dataset);
    EXPECT_EQ(H5Pget_layout(properties), H5D_CHUNKED);
    ASSERT_EQ(H5Pget_nfilters(properties), 1);
    unsigned flags = 0, config = 0;
    std::size_t values = 0;
    char name[64];
    EXPECT_EQ(H5Pget_filter2(properties, 0, &flags, &values, nullptr, sizeof(name), name, &config), H5Z_FILTER_FLETCHER32);
    H5Pclose(properties);
    H5Dclose(dataset);
}

namespace
{
// Writing `file` throws InputError naming it, with nothing on stderr.
void expectWriteError(const std::string &file, const BaseParticles &particles)
{
    ::testing::internal::CaptureStderr();
    std::string message;
    try
    {
        writeParticlesH5Part(file, particles);
    }
    catch (const InputError &error)
    {
        message = error.what();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    EXPECT_NE(message.find("'" + file + "'"), std::string::npos) << "message: " << message;
}
} // namespace

TEST_F(ParticleH5PartTest, UnwritableTargetsThrowAndLeaveNoFile)
{
    Sample s;
    fillSample(s, 5);
    // A folder that does not exist, and one under a regular file.
    expectWriteError(path("missing_folder/p.h5part"), s.particles);
    writeWholeFile(path("a_file"), "x");
    expectWriteError(path("a_file/p.h5part"), s.particles);
    // A folder nobody may create files in, root included.
    expectWriteError("/proc/bodyfit_test.h5part", s.particles);
    EXPECT_FALSE(fs::exists("/proc/bodyfit_test.h5part"));
    // The target a non-empty folder: HDF5 writes the temporary file, the rename fails and the
    // temporary file is removed.
    fs::create_directories(path("occupied.h5part/inside"));
    expectWriteError(path("occupied.h5part"), s.particles);
    std::vector<std::string> entries = folderEntries(folder_);
    std::sort(entries.begin(), entries.end());
    EXPECT_EQ(entries, (std::vector<std::string>{"a_file", "occupied.h5part"}));
    EXPECT_TRUE(fs::is_directory(path("occupied.h5part/inside")));
}

TEST_F(ParticleH5PartTest, ReadOnlyFolderThrowsAndLeavesNoFile)
{
    Sample s;
    fillSample(s, 5);
    const std::string locked = path("locked");
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    if (::access(locked.c_str(), W_OK) == 0)
        GTEST_SKIP() << "permissions do not bind for this user (root); UnwritableTargetsThrowAndLeaveNoFile "
                        "covers a folder root cannot write";
    expectWriteError(locked + "/p.h5part", s.particles);
    EXPECT_TRUE(folderEntries(locked).empty());
}
