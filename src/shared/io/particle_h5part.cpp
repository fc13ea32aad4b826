#include "particle_h5part.h"
#include "bodyfit_error.h"
#include "memory_estimate.h"
#include "written_files.h"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <new>
#include <set>
#include <stdexcept>
#include <system_error>
#include <unistd.h>
#include <utility>

namespace bodyfit
{
namespace
{
static_assert(Dimensions == 2 || Dimensions == 3, "H5Part output supports 2-D and 3-D builds");
static_assert(sizeof(Real) == 8 && std::numeric_limits<Real>::is_iec559, "H5Part output writes Real as float64");
static_assert(sizeof(int) == 4, "int variables are written as int32");

constexpr const char *kAxisNames[] = {"x", "y", "z"};
constexpr char kOrigin[] = "bodyfit";
constexpr unsigned kMaxCompactLinks = 65535; // HDF5's largest
constexpr hsize_t chunk_values = hsize_t(1) << 20; // 8 MB of float64: one chunk for most bodies

std::string stepGroupName(std::size_t step) { return "Step#" + std::to_string(step); }

// HDF5 prints its error stack on stderr by default; here failures become InputErrors instead. The
// previous handler comes back afterwards so that other HDF5 users in the process (h5py) keep theirs.
// The setting is per thread in a thread-safe HDF5, hence a guard per call, not one at start-up.
class QuietHdf5Errors
{
  public:
    QuietHdf5Errors()
    {
        saved_ = H5Eget_auto2(H5E_DEFAULT, &function_, &data_) >= 0;
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietHdf5Errors()
    {
        if (saved_)
            H5Eset_auto2(H5E_DEFAULT, function_, data_);
    }
    QuietHdf5Errors(const QuietHdf5Errors &) = delete;
    QuietHdf5Errors &operator=(const QuietHdf5Errors &) = delete;

  private:
    H5E_auto2_t function_ = nullptr;
    void *data_ = nullptr;
    bool saved_ = false;
};

herr_t keepInnermostError(unsigned depth, const H5E_error2_t *error, void *text)
{
    if (depth == 0 && error != nullptr && error->desc != nullptr)
        *static_cast<std::string *>(text) = error->desc;
    return 0;
}

// The innermost entry of HDF5's error stack (where the failure was found, e.g. "truncated file:
// eof = ..." or the operating system's message), as " (HDF5: ...)"; the stack is cleared.
std::string hdf5Detail()
{
    std::string text;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keepInnermostError, &text);
    H5Eclear2(H5E_DEFAULT);
    return text.empty() ? std::string() : " (HDF5: " + text + ")";
}

// An HDF5 identifier closed when it goes out of scope; close() reports whether closing worked.
class Handle
{
  public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    ~Handle()
    {
        if (id_ >= 0)
            closer_(id_);
    }
    Handle(const Handle &) = delete;
    Handle &operator=(const Handle &) = delete;

    explicit operator bool() const { return id_ >= 0; }
    hid_t get() const { return id_; }
    bool close()
    {
        const herr_t status = id_ >= 0 ? closer_(id_) : 0;
        id_ = -1;
        return status >= 0;
    }

  private:
    hid_t id_;
    Closer closer_;
};

// The file HDF5 writes before it is renamed onto the target: the same "<path>.tmp.<pid>" as
// AtomicFileWriter's, removed unless commit() renamed it.
class TemporaryPath
{
  public:
    explicit TemporaryPath(const std::string &path)
        : path_(path), temporary_(path + ".tmp." + std::to_string(::getpid()))
    {
    }
    ~TemporaryPath()
    {
        if (!committed_)
            std::remove(temporary_.c_str());
    }
    TemporaryPath(const TemporaryPath &) = delete;
    TemporaryPath &operator=(const TemporaryPath &) = delete;

    const std::string &get() const { return temporary_; }
    void commit()
    {
        std::error_code error;
        std::filesystem::rename(temporary_, path_, error);
        if (error)
            throw InputError("cannot rename '" + temporary_ + "' to '" + path_ + "': " + error.message());
        committed_ = true;
        recordFileWritten(path_);
    }

  private:
    std::string path_;
    std::string temporary_;
    bool committed_ = false;
};

// HDF5 link names cannot hold '/' (the path separator), be empty or be ".".
std::string datasetName(const std::string &name)
{
    if (name.empty() || name == ".")
        return "unnamed";
    std::string result = name;
    for (char &c : result)
        if (c == '/')
            c = '_';
    return result;
}

class DatasetNames
{
  public:
    std::string unique(const std::string &name)
    {
        const std::string base = datasetName(name);
        std::string candidate = base;
        for (int suffix = 1; used_.count(candidate); ++suffix)
            candidate = base + "_" + std::to_string(suffix);
        used_.insert(candidate);
        return candidate;
    }

  private:
    std::set<std::string> used_;
};

class H5PartWriter
{
  public:
    H5PartWriter(const std::string &path, const std::string &temporary) : what_("H5Part file '" + path + "'")
    {
        // The HDF5 1.8 file format (read by every HDF5 since 2008, ParaView's and h5py's included):
        // its superblock and object headers carry checksums, so damaged metadata reads as corrupt.
        Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        if (access)
            H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
        file_ = H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access ? access.get() : H5P_DEFAULT);
        if (file_ < 0)
            throw InputError("cannot create " + what_ + " under the temporary name '" + temporary + "'" +
                             hdf5Detail() + "; does the folder exist and is it writable?");
    }
    ~H5PartWriter()
    {
        if (file_ >= 0)
            H5Fclose(file_);
    }
    H5PartWriter(const H5PartWriter &) = delete;
    H5PartWriter &operator=(const H5PartWriter &) = delete;

    hid_t file() const { return file_; }

    [[noreturn]] void fail(const std::string &doing) const
    {
        throw InputError("cannot write " + what_ + ": " + doing + " failed" + hdf5Detail());
    }
    void check(bool ok, const std::string &doing) const
    {
        if (!ok)
            fail(doing);
    }

    void writeStringAttribute(hid_t owner, const char *name, const std::string &value) const
    {
        const std::string doing = std::string("writing attribute '") + name + "'";
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        check(static_cast<bool>(type), doing);
        check(H5Tset_size(type.get(), value.size() + 1) >= 0 && H5Tset_strpad(type.get(), H5T_STR_NULLTERM) >= 0,
              doing);
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        check(static_cast<bool>(space), doing);
        Handle attribute(H5Acreate2(owner, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        check(attribute && H5Awrite(attribute.get(), type.get(), value.c_str()) >= 0 && attribute.close(), doing);
    }

    void writeRealAttribute(hid_t owner, const char *name, double value) const
    {
        const std::string doing = std::string("writing attribute '") + name + "'";
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        check(static_cast<bool>(space), doing);
        Handle attribute(H5Acreate2(owner, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        check(attribute && H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &value) >= 0 && attribute.close(), doing);
    }

    // A 1-D dataset of `count` values stored as file_type, read from memory_type: in chunks, each
    // with HDF5's Fletcher-32 checksum, so that a reader (HDF5 itself: ours, ParaView's, h5py)
    // refuses data changed after it was written. No particles: contiguous (a chunk is not empty).
    void writeDataset(hid_t group, const std::string &name, hid_t file_type, hid_t memory_type, const void *values,
                      std::size_t count) const
    {
        const std::string doing = "writing dataset '" + name + "'";
        const hsize_t dims[1] = {static_cast<hsize_t>(count)};
        Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
        check(static_cast<bool>(space), doing);
        Handle creation(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        check(static_cast<bool>(creation), doing);
        if (count > 0)
        {
            const hsize_t chunk[1] = {std::min<hsize_t>(dims[0], chunk_values)};
            check(H5Pset_chunk(creation.get(), 1, chunk) >= 0 && H5Pset_fletcher32(creation.get()) >= 0, doing);
        }
        Handle dataset(H5Dcreate2(group, name.c_str(), file_type, space.get(), H5P_DEFAULT, creation.get(), H5P_DEFAULT),
                       H5Dclose);
        check(static_cast<bool>(dataset), doing);
        // Nothing to transfer for no particles (and HDF5 refuses a null buffer).
        if (count > 0)
            check(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) >= 0, doing);
        check(dataset.close(), doing);
    }

    // Closing flushes everything, so a full disk shows here.
    void close()
    {
        const herr_t status = H5Fclose(file_);
        file_ = -1;
        check(status >= 0, "closing the file (disk full?)");
    }

  private:
    std::string what_;
    hid_t file_ = -1;
};
} // namespace

void writeParticlesH5Part(const std::string &path, const BaseParticles &particles, double time_value)
{
    QuietHdf5Errors quiet;
    const std::size_t n = particles.size();
    TemporaryPath temporary(path);
    {
        H5PartWriter writer(path, temporary.get());
        writer.writeStringAttribute(writer.file(), "Origin", kOrigin);

        // Creation order tracked (and indexed, so that it can be iterated at any size): readers
        // list the datasets in the order written, not by name. The links stay in the group's
        // checksummed object header ("compact") however many there are, not in a separate heap.
        Handle group_properties(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
        writer.check(group_properties &&
                         H5Pset_link_creation_order(group_properties.get(),
                                                    H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) >= 0 &&
                         H5Pset_link_phase_change(group_properties.get(), kMaxCompactLinks, kMaxCompactLinks) >= 0,
                     "creating group 'Step#0'");
        Handle group(H5Gcreate2(writer.file(), stepGroupName(0).c_str(), H5P_DEFAULT, group_properties.get(), H5P_DEFAULT),
                     H5Gclose);
        writer.check(static_cast<bool>(group), "creating group 'Step#0'");
        writer.writeRealAttribute(group.get(), "TimeValue", time_value);

        DatasetNames names;
        std::vector<double> component(n);
        const auto writeComponents = [&](const ParticleVariable<Vecd> &vectors, const std::string *base) {
            for (int d = 0; d < 3; ++d)
            {
                for (std::size_t i = 0; i < n; ++i)
                    component[i] = d < Dimensions ? vectors[i][d] : Real(0);
                const std::string name = base ? *base + "_" + kAxisNames[d] : std::string(kAxisNames[d]);
                writer.writeDataset(group.get(), names.unique(name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                                    component.data(), n);
            }
        };
        writeComponents(particles.positions(), nullptr);
        writer.writeDataset(group.get(), names.unique("Volume"), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                            particles.volumes().data(), n);
        for (const std::string &name : particles.realVariableNames())
            if (name != "Volume" && particles.isOutput(name))
                writer.writeDataset(group.get(), names.unique(name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                                    particles.getVariable<Real>(name).data(), n);
        for (const std::string &name : particles.vectorVariableNames())
            if (name != "Position" && particles.isOutput(name))
                writeComponents(particles.getVariable<Vecd>(name), &name);
        for (const std::string &name : particles.variableNames<int>())
            if (particles.isOutput(name))
                writer.writeDataset(group.get(), names.unique(name), H5T_STD_I32LE, H5T_NATIVE_INT,
                                    particles.getVariable<int>(name).data(), n);

        writer.check(group.close(), "closing group 'Step#0'");
        writer.close();
    }
    temporary.commit();
}

const H5PartColumn *H5PartStep::find(const std::string &name) const
{
    for (const H5PartColumn &column : columns)
        if (column.name == name)
            return &column;
    return nullptr;
}

namespace
{
herr_t collectHardLink(hid_t, const char *name, const H5L_info_t *info, void *names)
{
    if (info->type == H5L_TYPE_HARD)
        static_cast<std::vector<std::string> *>(names)->push_back(name);
    return 0;
}

// Data stored in the file itself (contiguous or compact layout) cannot be larger than the file:
// a length beyond that is a corrupt or truncated file. Chunks may be compressed, or never
// written (read as the fill value), so only the memory check bounds chunked data.
void checkDeclaredSize(hid_t dataset, hid_t type, hsize_t count, std::uintmax_t file_bytes, const std::string &what,
                       const std::string &dataset_path)
{
    Handle properties(H5Dget_create_plist(dataset), H5Pclose);
    const H5D_layout_t layout = properties ? H5Pget_layout(properties.get()) : H5D_LAYOUT_ERROR;
    if (layout != H5D_CONTIGUOUS && layout != H5D_COMPACT)
        return;
    const std::size_t value_bytes = H5Tget_size(type);
    if (value_bytes == 0 || count > file_bytes / value_bytes)
        throw InputError(what + " is truncated or corrupt: dataset '" + dataset_path + "' declares " +
                         std::to_string(count) + " values of " + std::to_string(value_bytes) +
                         " bytes, more than the file's " + std::to_string(file_bytes) + " bytes hold");
}

// The values of a 1-D dataset, converted by HDF5 to memory_type.
template <typename Value>
void readValues(hid_t dataset, hid_t memory_type, std::size_t count, std::vector<Value> &values,
                const std::string &what, const std::string &dataset_path)
{
    try
    {
        values.resize(count);
    }
    catch (const std::bad_alloc &)
    {
        throw InputError(what + ": dataset '" + dataset_path + "' declares " + std::to_string(count) +
                         " values, more than fit in memory (corrupt file?)");
    }
    catch (const std::length_error &)
    {
        throw InputError(what + ": dataset '" + dataset_path + "' declares " + std::to_string(count) +
                         " values, more than fit in memory (corrupt file?)");
    }
    if (count > 0 && H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
        throw InputError(what + ": cannot read dataset '" + dataset_path +
                         "' (truncated or corrupt file, or changed after it was written: its checksum fails?)" +
                         hdf5Detail());
}
} // namespace

H5PartStep readH5PartStep(const std::string &path, std::size_t step)
{
    QuietHdf5Errors quiet;
    const std::string what = "H5Part file '" + path + "'";
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
        throw InputError(what + " does not exist or is not a regular file");
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    if (error)
        throw InputError("cannot read " + what + ": " + error.message());
    if (bytes == 0)
        throw InputError(what + " is empty");
    const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
    if (is_hdf5 < 0)
        throw InputError("cannot read " + what + hdf5Detail());
    if (is_hdf5 == 0)
        throw InputError(what + " is not an HDF5 file (it has no HDF5 signature)");

    Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file)
        throw InputError(what + " is truncated or corrupt: HDF5 cannot open it" + hdf5Detail());
    const std::string group_name = stepGroupName(step);
    const htri_t has_group = H5Lexists(file.get(), group_name.c_str(), H5P_DEFAULT);
    if (has_group < 0)
        throw InputError(what + " is corrupt: cannot look up group '" + group_name + "'" + hdf5Detail());
    if (has_group == 0)
        throw InputError(what + " has no group '" + group_name + "' (is it an H5Part file?)");
    Handle group(H5Gopen2(file.get(), group_name.c_str(), H5P_DEFAULT), H5Gclose);
    if (!group)
        throw InputError(what + ": '" + group_name + "' is not a readable group (corrupt file?)" + hdf5Detail());

    H5PartStep result;
    if (H5Aexists(group.get(), "TimeValue") > 0)
    {
        Handle attribute(H5Aopen(group.get(), "TimeValue", H5P_DEFAULT), H5Aclose);
        Handle type(attribute ? H5Aget_type(attribute.get()) : -1, H5Tclose);
        Handle space(attribute ? H5Aget_space(attribute.get()) : -1, H5Sclose);
        if (type && space && H5Tget_class(type.get()) == H5T_FLOAT && H5Sget_simple_extent_npoints(space.get()) == 1)
            result.has_time = H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &result.time) >= 0;
    }
    H5Eclear2(H5E_DEFAULT);

    // Creation order where the group tracks it, as writeParticlesH5Part's files do.
    H5_index_t order = H5_INDEX_NAME;
    {
        Handle properties(H5Gget_create_plist(group.get()), H5Pclose);
        unsigned flags = 0;
        if (properties && H5Pget_link_creation_order(properties.get(), &flags) >= 0 && (flags & H5P_CRT_ORDER_INDEXED))
            order = H5_INDEX_CRT_ORDER;
    }
    std::vector<std::string> names;
    if (H5Literate(group.get(), order, H5_ITER_INC, nullptr, collectHardLink, &names) < 0)
        throw InputError(what + " is corrupt: cannot list group '" + group_name + "'" + hdf5Detail());

    // Memory is checked before anything is allocated: a corrupt length must not exhaust it.
    const double available_memory = availableMemoryBytes();
    double memory_needed = 0.0;
    std::string first_name;
    for (const std::string &name : names)
    {
        const std::string dataset_path = group_name + "/" + name;
        Handle object(H5Oopen(group.get(), name.c_str(), H5P_DEFAULT), H5Oclose);
        if (!object)
            throw InputError(what + " is corrupt: cannot open '" + dataset_path + "'" + hdf5Detail());
        if (H5Iget_type(object.get()) != H5I_DATASET)
            continue;
        Handle space(H5Dget_space(object.get()), H5Sclose);
        Handle type(H5Dget_type(object.get()), H5Tclose);
        if (!space || !type)
            throw InputError(what + " is corrupt: cannot read the shape of '" + dataset_path + "'" + hdf5Detail());
        if (H5Sget_simple_extent_ndims(space.get()) != 1)
            continue;
        const H5T_class_t type_class = H5Tget_class(type.get());
        if (type_class != H5T_FLOAT && type_class != H5T_INTEGER)
            continue;
        const std::size_t value_bytes = H5Tget_size(type.get());
        if (value_bytes != 1 && value_bytes != 2 && value_bytes != 4 && value_bytes != 8)
            throw InputError(what + " is corrupt: dataset '" + dataset_path + "' has " + std::to_string(value_bytes) +
                             "-byte " + (type_class == H5T_FLOAT ? "floating-point" : "integer") +
                             " values (1, 2, 4 or 8 bytes expected)");
        hsize_t count = 0;
        if (H5Sget_simple_extent_dims(space.get(), &count, nullptr) != 1)
            throw InputError(what + " is corrupt: cannot read the shape of '" + dataset_path + "'" + hdf5Detail());
        checkDeclaredSize(object.get(), type.get(), count, bytes, what, dataset_path);
        memory_needed += 8.0 * static_cast<double>(count);
        if (memory_needed > 0.8 * available_memory)
            throw InputError(what + ": dataset '" + dataset_path + "' declares " + std::to_string(count) +
                             " values; with the step's other datasets they would need about " +
                             std::to_string(static_cast<long long>(memory_needed / 1.0e6)) + " MB, but only " +
                             std::to_string(static_cast<long long>(available_memory / 1.0e6)) +
                             " MB of memory is available (corrupt file?)");
        if (result.columns.empty())
        {
            result.particles = static_cast<std::size_t>(count);
            first_name = dataset_path;
        }
        else if (count != result.particles)
            throw InputError(what + ": dataset '" + dataset_path + "' has " + std::to_string(count) + " values but '" +
                             first_name + "' has " + std::to_string(result.particles) +
                             " (every dataset of a step holds one value per particle)");

        H5PartColumn column;
        column.name = name;
        column.is_integer = type_class == H5T_INTEGER;
        if (column.is_integer)
            readValues(object.get(), H5T_NATIVE_INT64, result.particles, column.integers, what, dataset_path);
        else
            readValues(object.get(), H5T_NATIVE_DOUBLE, result.particles, column.reals, what, dataset_path);
        result.columns.push_back(std::move(column));
    }
    return result;
}

void readParticlesH5Part(const std::string &path, BaseParticles &particles)
{
    const H5PartStep step = readH5PartStep(path, 0);
    const std::string what = "H5Part file '" + path + "'";
    const std::size_t n = step.particles;
    const auto datasetPath = [](const std::string &name) { return "Step#0/" + name; };
    // The column written for a variable name: the name itself, else as the writer spells it.
    const auto column = [&](const std::string &name) {
        const H5PartColumn *found = step.find(name);
        return found ? found : step.find(datasetName(name));
    };
    const auto realColumn = [&](const std::string &name) -> const std::vector<double> * {
        const H5PartColumn *found = column(name);
        if (found && found->is_integer)
            throw InputError(what + ": dataset '" + datasetPath(found->name) +
                             "' holds integers, but the particle variable '" + name + "' is Real");
        return found ? &found->reals : nullptr;
    };
    const auto requiredColumn = [&](const std::string &name) {
        const std::vector<double> *values = realColumn(name);
        if (!values)
            throw InputError(what + " has no dataset '" + datasetPath(name) + "'");
        return values;
    };
    const auto checkFinite = [&](const std::vector<double> &values, const std::string &name) {
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(values[i]))
                throw InputError(what + ": particle " + std::to_string(i) + " has a " +
                                 (std::isnan(values[i]) ? "NaN" : "infinite") + " " + name);
    };

    // Everything is checked before the particles change.
    const std::vector<double> *axes[3] = {nullptr, nullptr, nullptr};
    for (int d = 0; d < Dimensions; ++d)
    {
        axes[d] = requiredColumn(kAxisNames[d]);
        checkFinite(*axes[d], std::string("position ") + kAxisNames[d]);
    }
    if (Dimensions == 2)
        if (const std::vector<double> *z = realColumn("z"))
            for (std::size_t i = 0; i < n; ++i)
                if ((*z)[i] != 0.0)
                    throw InputError(what + " holds 3-D particles (particle " + std::to_string(i) +
                                     " has z != 0) but this is a 2-D build");
    const std::vector<double> *volumes = requiredColumn("Volume");
    checkFinite(*volumes, "volume");

    std::vector<std::pair<std::string, const std::vector<double> *>> reals;
    for (const std::string &name : particles.realVariableNames())
        if (name != "Volume")
            if (const std::vector<double> *values = realColumn(name))
                reals.emplace_back(name, values);
    std::vector<std::pair<std::string, std::array<const std::vector<double> *, Dimensions>>> vectors;
    for (const std::string &name : particles.vectorVariableNames())
    {
        if (name == "Position")
            continue;
        std::array<const std::vector<double> *, Dimensions> components{};
        bool complete = true;
        for (int d = 0; d < Dimensions; ++d)
        {
            const H5PartColumn *found = column(name + "_" + kAxisNames[d]);
            complete = complete && found;
            if (found)
                components[d] = realColumn(found->name);
        }
        if (complete)
            vectors.emplace_back(name, components);
    }
    std::vector<std::pair<std::string, const std::vector<std::int64_t> *>> ints;
    for (const std::string &name : particles.variableNames<int>())
    {
        const H5PartColumn *found = column(name);
        if (!found)
            continue;
        if (!found->is_integer)
            throw InputError(what + ": dataset '" + datasetPath(found->name) +
                             "' holds floating-point values, but the particle variable '" + name + "' is int");
        for (std::size_t i = 0; i < n; ++i)
            if (found->integers[i] < std::numeric_limits<int>::min() || found->integers[i] > std::numeric_limits<int>::max())
                throw InputError(what + ": dataset '" + datasetPath(found->name) + "' value " +
                                 std::to_string(found->integers[i]) + " of particle " + std::to_string(i) +
                                 " does not fit the int variable '" + name + "'");
        ints.emplace_back(name, &found->integers);
    }

    particles.resize(n);
    ParticleVariable<Vecd> &positions = particles.positions();
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < Dimensions; ++d)
            positions[i][d] = (*axes[d])[i];
    particles.volumes().assign(volumes->begin(), volumes->end());
    for (const auto &[name, values] : reals)
        particles.getVariable<Real>(name).assign(values->begin(), values->end());
    for (const auto &[name, components] : vectors)
    {
        ParticleVariable<Vecd> &variable = particles.getVariable<Vecd>(name);
        for (std::size_t i = 0; i < n; ++i)
            for (int d = 0; d < Dimensions; ++d)
                variable[i][d] = (*components[d])[i];
    }
    for (const auto &[name, values] : ints)
    {
        ParticleVariable<int> &variable = particles.getVariable<int>(name);
        for (std::size_t i = 0; i < n; ++i)
            variable[i] = static_cast<int>((*values)[i]);
    }
}
} // namespace bodyfit
