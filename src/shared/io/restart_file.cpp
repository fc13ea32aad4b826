#include "restart_file.h"
#include "atomic_file.h"
#include "bodyfit_error.h"
#include "sph_body.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>

namespace bodyfit
{
namespace
{
static_assert(sizeof(Real) == 8 && std::numeric_limits<Real>::is_iec559, "Real must be an IEEE 754 double");

constexpr char kMagic[16] = "BODYFIT-RESTART"; // 15 characters and the terminating zero
constexpr std::uint32_t kVersion = 2;
constexpr std::size_t kHashBytes = 8;

std::uint64_t fnv1a(const char *data, std::size_t size)
{
    std::uint64_t hash = 14695981039346656037ull;
    for (std::size_t k = 0; k < size; ++k)
        hash = (hash ^ static_cast<unsigned char>(data[k])) * 1099511628211ull;
    return hash;
}

class ByteWriter
{
  public:
    void u32(std::uint32_t value) { unsignedBytes(value, 4); }
    void i32(std::int32_t value) { unsignedBytes(static_cast<std::uint32_t>(value), 4); }
    void u64(std::uint64_t value) { unsignedBytes(value, 8); }
    void i64(std::int64_t value) { unsignedBytes(static_cast<std::uint64_t>(value), 8); }
    void real(Real value)
    {
        std::uint64_t bits;
        std::memcpy(&bits, &value, 8);
        u64(bits);
    }
    void text(const std::string &value)
    {
        u32(static_cast<std::uint32_t>(value.size()));
        bytes_.insert(bytes_.end(), value.begin(), value.end());
    }
    void raw(const char *data, std::size_t size) { bytes_.insert(bytes_.end(), data, data + size); }
    const std::vector<char> &bytes() const { return bytes_; }

  private:
    void unsignedBytes(std::uint64_t value, int count)
    {
        for (int k = 0; k < count; ++k)
            bytes_.push_back(static_cast<char>((value >> (8 * k)) & 0xffu));
    }
    std::vector<char> bytes_;
};

class ByteReader
{
  public:
    ByteReader(const std::vector<char> &bytes, const std::string &what) : bytes_(bytes), what_(what) {}

    std::uint64_t unsignedBytes(int count)
    {
        need(static_cast<std::size_t>(count));
        std::uint64_t value = 0;
        for (int k = count - 1; k >= 0; --k)
            value = (value << 8) | static_cast<unsigned char>(bytes_[position_ + k]);
        position_ += count;
        return value;
    }
    std::uint32_t u32() { return static_cast<std::uint32_t>(unsignedBytes(4)); }
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    std::uint64_t u64() { return unsignedBytes(8); }
    std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
    Real real()
    {
        const std::uint64_t bits = u64();
        Real value;
        std::memcpy(&value, &bits, 8);
        return value;
    }
    std::string text()
    {
        const std::uint32_t size = u32();
        need(size);
        std::string value(bytes_.data() + position_, size);
        position_ += size;
        return value;
    }
    void need(std::uint64_t size) const
    {
        if (size > bytes_.size() - position_)
            throw InputError(what_ + " is truncated: it ends after " + std::to_string(bytes_.size()) +
                             " bytes, in the middle of its data");
    }
    bool atEnd() const { return position_ == bytes_.size(); }

  private:
    const std::vector<char> &bytes_;
    const std::string &what_;
    std::size_t position_ = 0;
};

// Scalars of each particle variable type, so one loop writes and reads all four.
template <typename T>
struct Components;
template <>
struct Components<int>
{
    static void put(ByteWriter &w, const int &v) { w.i32(v); }
    static void get(ByteReader &r, int &v) { v = r.i32(); }
    static constexpr std::size_t bytes = 4;
};
template <>
struct Components<Real>
{
    static void put(ByteWriter &w, const Real &v) { w.real(v); }
    static void get(ByteReader &r, Real &v) { v = r.real(); }
    static constexpr std::size_t bytes = 8;
};
template <>
struct Components<Vecd>
{
    static void put(ByteWriter &w, const Vecd &v)
    {
        for (int d = 0; d < Dimensions; ++d)
            w.real(v[d]);
    }
    static void get(ByteReader &r, Vecd &v)
    {
        for (int d = 0; d < Dimensions; ++d)
            v[d] = r.real();
    }
    static constexpr std::size_t bytes = 8 * Dimensions;
};
template <>
struct Components<Matd>
{
    static void put(ByteWriter &w, const Matd &v)
    {
        for (int k = 0; k < Dimensions * Dimensions; ++k)
            w.real(v.data()[k]);
    }
    static void get(ByteReader &r, Matd &v)
    {
        for (int k = 0; k < Dimensions * Dimensions; ++k)
            v.data()[k] = r.real();
    }
    static constexpr std::size_t bytes = 8 * Dimensions * Dimensions;
};

template <typename T>
void writeVariables(ByteWriter &writer, const BaseParticles &particles)
{
    const auto &names = particles.variableNames<T>();
    writer.u32(static_cast<std::uint32_t>(names.size()));
    for (const auto &name : names)
    {
        writer.text(name);
        for (const T &value : particles.getVariable<T>(name))
            Components<T>::put(writer, value);
    }
}

// A body's variables decoded from the file, applied only once the whole file has been checked.
struct BodyData
{
    std::uint64_t particles = 0;
    std::map<std::string, std::vector<int>> ints;
    std::map<std::string, std::vector<Real>> reals;
    std::map<std::string, std::vector<Vecd>> vectors;
    std::map<std::string, std::vector<Matd>> matrices;
    template <typename T>
    std::map<std::string, std::vector<T>> &of();
};
template <>
std::map<std::string, std::vector<int>> &BodyData::of<int>() { return ints; }
template <>
std::map<std::string, std::vector<Real>> &BodyData::of<Real>() { return reals; }
template <>
std::map<std::string, std::vector<Vecd>> &BodyData::of<Vecd>() { return vectors; }
template <>
std::map<std::string, std::vector<Matd>> &BodyData::of<Matd>() { return matrices; }

template <typename T>
void readVariables(ByteReader &reader, const SPHBody &body, BodyData &data, const std::string &what)
{
    const std::uint32_t count = reader.u32();
    const auto &registered = body.particles().variableNames<T>();
    std::set<std::string> in_file;
    for (std::uint32_t k = 0; k < count; ++k)
    {
        const std::string name = reader.text();
        if (!body.particles().hasVariable<T>(name))
            throw InputError(what + " holds the " + particleVariableTypeName<T>() + " variable '" + name +
                             "' of body '" + body.name() + "', which this run does not register: it was written "
                             "by another setup");
        reader.need(data.particles * Components<T>::bytes);
        std::vector<T> values(data.particles);
        for (T &value : values)
            Components<T>::get(reader, value);
        data.of<T>()[name] = std::move(values);
        in_file.insert(name);
    }
    for (const auto &name : registered)
        if (!in_file.count(name))
            throw InputError(what + " lacks the " + std::string(particleVariableTypeName<T>()) + " variable '" +
                             name + "' that body '" + body.name() + "' registers: it was written by another setup");
}

template <typename T>
void applyVariables(BodyData &data, BaseParticles &particles)
{
    for (auto &[name, values] : data.of<T>())
        particles.getVariable<T>(name).swap(values);
}

std::string roleName(BodyRole role)
{
    switch (role)
    {
    case BodyRole::Fluid: return "fluid";
    case BodyRole::Solid: return "solid";
    case BodyRole::Observer: return "observer";
    default: return "generic";
    }
}
} // namespace

std::uint64_t restartFileHash(const char *data, std::size_t size) { return fnv1a(data, size); }

std::int64_t RestartState::counter(const std::string &name) const
{
    for (const auto &[key, value] : counters)
        if (key == name)
            return value;
    throw InputError("the restart file has no counter '" + name + "'");
}

Real RestartState::value(const std::string &name) const
{
    for (const auto &[key, value] : values)
        if (key == name)
            return value;
    throw InputError("the restart file has no value '" + name + "'");
}

const std::vector<Real> &RestartState::seriesNamed(const std::string &name) const
{
    for (const auto &[key, values] : series)
        if (key == name)
            return values;
    throw InputError("the restart file has no series '" + name + "'");
}

void writeRestartFile(const std::string &path, const SPHSystem &system, const RestartState &state)
{
    ByteWriter writer;
    writer.raw(kMagic, sizeof(kMagic));
    writer.u32(kVersion);
    writer.u32(static_cast<std::uint32_t>(Dimensions));
    writer.real(system.referenceSpacing());
    for (int d = 0; d < Dimensions; ++d)
        writer.real(system.domain().lower[d]);
    for (int d = 0; d < Dimensions; ++d)
        writer.real(system.domain().upper[d]);
    writer.real(state.time);
    writer.u32(static_cast<std::uint32_t>(state.counters.size()));
    for (const auto &[name, value] : state.counters)
    {
        writer.text(name);
        writer.i64(value);
    }
    writer.u32(static_cast<std::uint32_t>(state.values.size()));
    for (const auto &[name, value] : state.values)
    {
        writer.text(name);
        writer.real(value);
    }
    writer.u32(static_cast<std::uint32_t>(state.identity.size()));
    for (const auto &[name, value] : state.identity)
    {
        writer.text(name);
        writer.text(value);
    }
    writer.u32(static_cast<std::uint32_t>(state.series.size()));
    for (const auto &[name, values] : state.series)
    {
        writer.text(name);
        writer.u64(values.size());
        for (const Real value : values)
            writer.real(value);
    }
    writer.u32(static_cast<std::uint32_t>(system.bodies().size()));
    for (const SPHBody *body : system.bodies())
    {
        writer.text(body->name());
        writer.i32(static_cast<std::int32_t>(body->role()));
        writer.u64(body->particles().size());
        writeVariables<int>(writer, body->particles());
        writeVariables<Real>(writer, body->particles());
        writeVariables<Vecd>(writer, body->particles());
        writeVariables<Matd>(writer, body->particles());
    }
    writer.u64(fnv1a(writer.bytes().data(), writer.bytes().size()));
    AtomicFileWriter file(path);
    file.stream().write(writer.bytes().data(), static_cast<std::streamsize>(writer.bytes().size()));
    file.commit();
}

RestartState readRestartFile(const std::string &path, SPHSystem &system, const std::function<void(const RestartState &)> &check_identity)
{
    const std::string what = "restart file '" + path + "'";
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
        throw InputError(what + " does not exist or is not a regular file");
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail())
        throw InputError("cannot read " + what);
    if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
        throw InputError(what + " is not a bodyfit restart file (it does not start with \"BODYFIT-RESTART\")");

    ByteReader header(bytes, what);
    header.unsignedBytes(8), header.unsignedBytes(8); // the magic
    const std::uint32_t version = header.u32();
    if (version != kVersion)
        throw InputError(what + " has format version " + std::to_string(version) + "; this build reads version " +
                         std::to_string(kVersion) + ": start the run again without resuming");
    if (bytes.size() < sizeof(kMagic) + 4 + kHashBytes)
        throw InputError(what + " is truncated: it ends after " + std::to_string(bytes.size()) + " bytes");
    const std::vector<char> content(bytes.begin(), bytes.end() - kHashBytes);
    const std::vector<char> stored_hash(bytes.end() - kHashBytes, bytes.end());
    if (ByteReader(stored_hash, what).u64() != fnv1a(content.data(), content.size()))
        throw InputError(what + " is corrupt or truncated: its hash does not match its " + std::to_string(bytes.size()) +
                         " bytes (it was changed after it was written)");
    ByteReader reader(content, what);
    reader.unsignedBytes(8), reader.unsignedBytes(8), reader.u32(); // the magic and the version
    const std::uint32_t dimension = reader.u32();
    if (dimension != static_cast<std::uint32_t>(Dimensions))
        throw InputError(what + " holds a " + std::to_string(dimension) + "-D system but this is a " +
                         std::to_string(Dimensions) + "-D build");
    const Real dx = reader.real();
    if (dx != system.referenceSpacing())
        throw InputError(what + " was written with particle spacing " + std::to_string(dx) + ", this system has " +
                         std::to_string(system.referenceSpacing()) + ": another resolution or case");
    Vecd corners[2];
    for (Vecd &corner : corners)
        for (int d = 0; d < Dimensions; ++d)
            corner[d] = reader.real();

    RestartState state;
    state.time = reader.real();
    const std::uint32_t counters = reader.u32();
    for (std::uint32_t k = 0; k < counters; ++k)
    {
        std::string name = reader.text();
        state.counters.emplace_back(std::move(name), reader.i64());
    }
    const std::uint32_t values = reader.u32();
    for (std::uint32_t k = 0; k < values; ++k)
    {
        std::string name = reader.text();
        state.values.emplace_back(std::move(name), reader.real());
    }
    const std::uint32_t identity = reader.u32();
    for (std::uint32_t k = 0; k < identity; ++k)
    {
        std::string name = reader.text();
        state.identity.emplace_back(std::move(name), reader.text());
    }
    // Another run's file is best refused by the setting that differs, before what follows from it.
    if (check_identity)
        check_identity(state);
    for (int corner = 0; corner < 2; ++corner)
        for (int d = 0; d < Dimensions; ++d)
        {
            const Real value = corners[corner][d];
            const Real expected = corner == 0 ? system.domain().lower[d] : system.domain().upper[d];
            if (value != expected)
                throw InputError(what + " was written for another domain (" + std::string(corner ? "upper" : "lower") +
                                 " corner, axis " + std::to_string(d) + ": " + std::to_string(value) + " vs " +
                                 std::to_string(expected) + ")");
        }
    const std::uint32_t series = reader.u32();
    for (std::uint32_t k = 0; k < series; ++k)
    {
        std::string name = reader.text();
        const std::uint64_t length = reader.u64();
        if (length > content.size() / 8)
            throw InputError(what + " is corrupt: series '" + name + "' declares " + std::to_string(length) +
                             " values, more than the file can hold");
        std::vector<Real> values(length);
        for (Real &value : values)
            value = reader.real();
        state.series.emplace_back(std::move(name), std::move(values));
    }

    const std::uint32_t body_count = reader.u32();
    const auto &bodies = system.bodies();
    if (body_count != bodies.size())
        throw InputError(what + " holds " + std::to_string(body_count) + " bodies, this system has " +
                         std::to_string(bodies.size()) + ": it belongs to another system");
    std::vector<BodyData> data(body_count);
    for (std::uint32_t b = 0; b < body_count; ++b)
    {
        const SPHBody &body = *bodies[b];
        const std::string name = reader.text();
        const auto role = static_cast<BodyRole>(reader.i32());
        if (name != body.name() || role != body.role())
            throw InputError(what + ": body " + std::to_string(b + 1) + " is the " + roleName(role) + " body '" + name +
                             "', but this system's is the " + roleName(body.role()) + " body '" + body.name() +
                             "': it belongs to another system");
        data[b].particles = reader.u64();
        if (data[b].particles > content.size())
            throw InputError(what + " is corrupt: body '" + name + "' declares " + std::to_string(data[b].particles) +
                             " particles, more than the file's " + std::to_string(bytes.size()) + " bytes can hold");
        readVariables<int>(reader, body, data[b], what);
        readVariables<Real>(reader, body, data[b], what);
        readVariables<Vecd>(reader, body, data[b], what);
        readVariables<Matd>(reader, body, data[b], what);
    }
    if (!reader.atEnd())
        throw InputError(what + " has trailing data after its last body");

    for (std::uint32_t b = 0; b < body_count; ++b)
    {
        BaseParticles &particles = bodies[b]->particles();
        particles.resize(static_cast<std::size_t>(data[b].particles));
        applyVariables<int>(data[b], particles);
        applyVariables<Real>(data[b], particles);
        applyVariables<Vecd>(data[b], particles);
        applyVariables<Matd>(data[b], particles);
        bodies[b]->updateNeighbourLists();
    }
    return state;
}
} // namespace bodyfit
