#include "particle_output.h"
#include "atomic_file.h"
#include "bodyfit_error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <system_error>
#include <vector>

namespace bodyfit
{
namespace
{
static_assert(Dimensions == 2 || Dimensions == 3, "particle output supports 2-D and 3-D builds");
// Raw float64 output copies the bit pattern, which is only meaningful for IEEE doubles.
static_assert(sizeof(Real) == 8 && std::numeric_limits<Real>::is_iec559, "Real must be an IEEE 754 double");

constexpr char kReloadMagic[] = "BODYFIT-RELOAD";
constexpr std::size_t kReloadMagicSize = sizeof(kReloadMagic) - 1;
constexpr std::uint32_t kReloadVersion = 2, kReloadVersionWithoutIdentity = 1;
constexpr std::uint32_t kReloadLongestName = 4096;
constexpr std::uint64_t kReloadHeaderSize = kReloadMagicSize + 4 + 4 + 8;
constexpr std::uint64_t kReloadBytesPerParticle = (Dimensions + 1) * sizeof(Real);
constexpr const char *kAxisNames[] = {"x", "y", "z"};
constexpr std::size_t kBufferSize = 1 << 20;

// Byte-by-byte shifts give little-endian files on any host; on x86 the compiler turns them
// back into plain stores. Buffering keeps 2 M-particle files from paying per-value stream costs.
class LittleEndianWriter
{
  public:
    explicit LittleEndianWriter(std::ostream &out) : out_(out) { buffer_.reserve(kBufferSize); }

    void putBytes(const char *data, std::size_t size)
    {
        if (buffer_.size() + size > kBufferSize)
            flush();
        buffer_.insert(buffer_.end(), data, data + size);
    }
    void putUint32(std::uint32_t value)
    {
        char bytes[4];
        for (int i = 0; i < 4; ++i)
            bytes[i] = static_cast<char>((value >> (8 * i)) & 0xffu);
        putBytes(bytes, 4);
    }
    void putUint64(std::uint64_t value)
    {
        char bytes[8];
        for (int i = 0; i < 8; ++i)
            bytes[i] = static_cast<char>((value >> (8 * i)) & 0xffu);
        putBytes(bytes, 8);
    }
    void putInt64(std::int64_t value) { putUint64(static_cast<std::uint64_t>(value)); }
    void putReal(Real value)
    {
        std::uint64_t bits;
        std::memcpy(&bits, &value, sizeof(bits));
        putUint64(bits);
    }
    // Not done in a destructor: a failing flush during stack unwinding must not terminate.
    void flush()
    {
        out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }

  private:
    std::ostream &out_;
    std::vector<char> buffer_;
};

std::uint32_t decodeUint32(const unsigned char *bytes)
{
    std::uint32_t value = 0;
    for (int i = 3; i >= 0; --i)
        value = (value << 8) | bytes[i];
    return value;
}

std::uint64_t decodeUint64(const unsigned char *bytes)
{
    std::uint64_t value = 0;
    for (int i = 7; i >= 0; --i)
        value = (value << 8) | bytes[i];
    return value;
}

Real decodeReal(const unsigned char *bytes)
{
    const std::uint64_t bits = decodeUint64(bytes);
    Real value;
    std::memcpy(&value, &bits, sizeof(value));
    return value;
}

std::string xmlEscape(const std::string &text)
{
    std::string escaped;
    for (char c : text)
    {
        switch (c)
        {
        case '&': escaped += "&amp;"; break;
        case '<': escaped += "&lt;"; break;
        case '>': escaped += "&gt;"; break;
        case '"': escaped += "&quot;"; break;
        default: escaped += c;
        }
    }
    return escaped;
}

std::string csvField(const std::string &text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text)
    {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

// Variables that output lists besides Position and Volume, in registration order.
std::vector<std::string> otherNames(const std::vector<std::string> &names, const std::string &skipped)
{
    std::vector<std::string> others;
    for (const auto &name : names)
        if (name != skipped)
            others.push_back(name);
    return others;
}

// One appended block of the VTP file: a UInt64 byte count followed by the raw values.
struct VtpArray
{
    std::string name;
    std::string type;
    int components;
    std::uint64_t values;
    std::uint64_t offset;
    std::uint64_t bytes() const { return values * 8; }
};

void writeVtpArrayTag(std::ostream &out, const VtpArray &array, const char *indent)
{
    out << indent << "<DataArray type=\"" << array.type << "\" Name=\"" << xmlEscape(array.name)
        << "\" NumberOfComponents=\"" << array.components << "\" format=\"appended\" offset=\""
        << array.offset << "\"/>\n";
}

void putVectorsPadded(LittleEndianWriter &writer, const ParticleVariable<Vecd> &vectors)
{
    for (const Vecd &v : vectors)
        for (int d = 0; d < 3; ++d)
            writer.putReal(d < Dimensions ? v[d] : Real(0));
}
} // namespace

void writeParticlesVtp(const std::string &path, const BaseParticles &particles)
{
    const std::uint64_t n = particles.size();
    // Only the variables chosen for output (all when none are chosen); positions always.
    std::vector<std::string> reals, vectors;
    for (const auto &name : particles.realVariableNames())
        if (particles.isOutput(name))
            reals.push_back(name);
    for (const auto &name : otherNames(particles.vectorVariableNames(), "Position"))
        if (particles.isOutput(name))
            vectors.push_back(name);

    // Offsets count from the '_' that opens the appended data, each block including its header.
    std::vector<VtpArray> point_data;
    std::uint64_t offset = 0;
    auto add = [&offset, n](const std::string &name, const std::string &type, int components) {
        VtpArray array{name, type, components, n * static_cast<std::uint64_t>(components), offset};
        offset += 8 + array.bytes();
        return array;
    };
    for (const auto &name : reals)
        point_data.push_back(add(name, "Float64", 1));
    for (const auto &name : vectors)
        point_data.push_back(add(name, "Float64", 3));
    const VtpArray points = add("Position", "Float64", 3);
    const VtpArray connectivity = add("connectivity", "Int64", 1);
    const VtpArray offsets = add("offsets", "Int64", 1);

    AtomicFileWriter file(path);
    std::ostream &out = file.stream();
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <PolyData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    out << "      <PointData" << (reals.empty() ? "" : " Scalars=\"" + xmlEscape(reals.front()) + "\"") << ">\n";
    for (const auto &array : point_data)
        writeVtpArrayTag(out, array, "        ");
    out << "      </PointData>\n"
        << "      <Points>\n";
    writeVtpArrayTag(out, points, "        ");
    out << "      </Points>\n"
        << "      <Verts>\n";
    writeVtpArrayTag(out, connectivity, "        ");
    writeVtpArrayTag(out, offsets, "        ");
    out << "      </Verts>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "  <AppendedData encoding=\"raw\">\n"
        << "   _";

    LittleEndianWriter writer(out);
    std::size_t k = 0;
    for (const auto &name : reals)
    {
        writer.putUint64(point_data[k++].bytes());
        for (Real value : particles.getVariable<Real>(name))
            writer.putReal(value);
    }
    for (const auto &name : vectors)
    {
        writer.putUint64(point_data[k++].bytes());
        putVectorsPadded(writer, particles.getVariable<Vecd>(name));
    }
    writer.putUint64(points.bytes());
    putVectorsPadded(writer, particles.positions());
    writer.putUint64(connectivity.bytes());
    for (std::uint64_t i = 0; i < n; ++i)
        writer.putInt64(static_cast<std::int64_t>(i));
    // VTK XML offsets mark where each cell ends, so a vertex cell i ends at i + 1.
    writer.putUint64(offsets.bytes());
    for (std::uint64_t i = 0; i < n; ++i)
        writer.putInt64(static_cast<std::int64_t>(i + 1));
    writer.flush();
    out << "\n  </AppendedData>\n"
        << "</VTKFile>\n";
    file.commit();
}

void writeParticlesCsv(const std::string &path, const BaseParticles &particles)
{
    const std::vector<std::string> real_names = otherNames(particles.realVariableNames(), "Volume");
    const std::vector<std::string> vector_names = otherNames(particles.vectorVariableNames(), "Position");
    std::vector<const ParticleVariable<Real> *> reals;
    std::vector<const ParticleVariable<Vecd> *> vectors;

    // Three axes whatever the build, z = 0 in 2-D, as in the VTP file: scripts read either alike.
    std::string header;
    for (int d = 0; d < 3; ++d)
        header += std::string(kAxisNames[d]) + ",";
    header += "volume";
    for (const auto &name : real_names)
    {
        header += "," + csvField(name);
        reals.push_back(&particles.getVariable<Real>(name));
    }
    for (const auto &name : vector_names)
    {
        for (int d = 0; d < 3; ++d)
            header += "," + csvField(name + "_" + kAxisNames[d]);
        vectors.push_back(&particles.getVariable<Vecd>(name));
    }

    AtomicFileWriter file(path);
    std::ostream &out = file.stream();
    out << header << "\n";

    // to_chars is locale-independent and much faster than streams; %.17g-style output round-trips.
    std::string buffer;
    buffer.reserve(kBufferSize + 4096);
    auto append = [&buffer](Real value, char separator) {
        char text[32];
        const auto result = std::to_chars(text, text + sizeof(text), value, std::chars_format::general, 17);
        buffer.append(text, result.ptr);
        buffer += separator;
    };
    const auto &positions = particles.positions();
    const auto &volumes = particles.volumes();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        for (int d = 0; d < 3; ++d)
            append(d < Dimensions ? positions[i][d] : Real(0), ',');
        append(volumes[i], ',');
        for (const auto *variable : reals)
            append((*variable)[i], ',');
        for (const auto *variable : vectors)
            for (int d = 0; d < 3; ++d)
                append(d < Dimensions ? (*variable)[i][d] : Real(0), ',');
        buffer.back() = '\n';
        if (buffer.size() >= kBufferSize)
        {
            out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
            buffer.clear();
        }
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    file.commit();
}

void writeReloadFile(const std::string &path, const BaseParticles &particles, const ReloadIdentity &identity)
{
    if (identity.known && identity.body_name.size() > kReloadLongestName)
        throw InputError("reload file '" + path + "': the body's name is longer than " +
                         std::to_string(kReloadLongestName) + " bytes");
    AtomicFileWriter file(path);
    LittleEndianWriter writer(file.stream());
    writer.putBytes(kReloadMagic, kReloadMagicSize);
    writer.putUint32(identity.known ? kReloadVersion : kReloadVersionWithoutIdentity);
    writer.putUint32(static_cast<std::uint32_t>(Dimensions));
    writer.putUint64(particles.size());
    if (identity.known)
    {
        writer.putUint32(static_cast<std::uint32_t>(identity.body_name.size()));
        writer.putBytes(identity.body_name.data(), identity.body_name.size());
        writer.putReal(identity.dx);
        for (const Vecd *corner : {&identity.domain.lower, &identity.domain.upper})
            for (int d = 0; d < Dimensions; ++d)
                writer.putReal((*corner)[d]);
    }
    for (const Vecd &position : particles.positions())
        for (int d = 0; d < Dimensions; ++d)
            writer.putReal(position[d]);
    for (Real volume : particles.volumes())
        writer.putReal(volume);
    writer.flush();
    file.commit();
}

void readReloadFile(const std::string &path, BaseParticles &particles, ReloadIdentity *identity_read)
{
    const std::string what = "reload file '" + path + "'";
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
        throw InputError(what + " does not exist or is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError("cannot open " + what + " for reading");
    in.seekg(0, std::ios::end);
    const std::uint64_t actual = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0, std::ios::beg);

    unsigned char header[kReloadHeaderSize] = {};
    const std::size_t header_read = static_cast<std::size_t>(std::min<std::uint64_t>(actual, kReloadHeaderSize));
    in.read(reinterpret_cast<char *>(header), static_cast<std::streamsize>(header_read));
    if (!in)
        throw InputError("cannot read " + what);

    if (actual == 0)
        throw InputError(what + " is empty: expected at least " + std::to_string(kReloadHeaderSize) +
                         " bytes for the header, found 0 bytes");
    const std::size_t magic_read = std::min(header_read, kReloadMagicSize);
    if (std::memcmp(header, kReloadMagic, magic_read) != 0)
        throw InputError(what + " is not a bodyfit reload file (it does not start with \"" +
                         std::string(kReloadMagic) + "\")");
    if (actual < kReloadHeaderSize)
        throw InputError(what + " is truncated: expected at least " + std::to_string(kReloadHeaderSize) +
                         " bytes for the header, found " + std::to_string(actual) + " bytes");

    const std::uint32_t version = decodeUint32(header + kReloadMagicSize);
    const std::uint32_t dimension = decodeUint32(header + kReloadMagicSize + 4);
    const std::uint64_t count = decodeUint64(header + kReloadMagicSize + 8);
    if (version != kReloadVersion && version != kReloadVersionWithoutIdentity)
        throw InputError(what + " has format version " + std::to_string(version) + "; this build reads versions " +
                         std::to_string(kReloadVersionWithoutIdentity) + " and " + std::to_string(kReloadVersion));
    if (dimension != static_cast<std::uint32_t>(Dimensions))
        throw InputError(what + " holds " + std::to_string(dimension) + "-D particles but this is a " +
                         std::to_string(Dimensions) + "-D build");
    // Version 2: the identity between the header and the particles.
    ReloadIdentity identity;
    std::uint64_t header_size = kReloadHeaderSize;
    if (version == kReloadVersion)
    {
        unsigned char length_bytes[4] = {};
        if (actual < header_size + 4 || !in.read(reinterpret_cast<char *>(length_bytes), 4))
            throw InputError(what + " is truncated: its header ends before the body's identity");
        const std::uint32_t length = decodeUint32(length_bytes);
        if (length > kReloadLongestName)
            throw InputError(what + " is corrupt: it declares a body name of " + std::to_string(length) + " bytes");
        const std::uint64_t identity_size = 4 + std::uint64_t(length) + (1 + 2 * Dimensions) * sizeof(Real);
        if (actual < header_size + identity_size)
            throw InputError(what + " is truncated: expected at least " + std::to_string(header_size + identity_size) +
                             " bytes for the header and the body's identity, found " + std::to_string(actual) + " bytes");
        std::vector<unsigned char> bytes(identity_size - 4);
        in.read(reinterpret_cast<char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!in)
            throw InputError("cannot read " + what);
        identity.known = true;
        identity.body_name.assign(reinterpret_cast<const char *>(bytes.data()), length);
        const unsigned char *reals = bytes.data() + length;
        identity.dx = decodeReal(reals);
        for (int d = 0; d < Dimensions; ++d)
        {
            identity.domain.lower[d] = decodeReal(reals + 8 * (1 + d));
            identity.domain.upper[d] = decodeReal(reals + 8 * (1 + Dimensions + d));
        }
        header_size += identity_size;
    }
    const std::uint64_t max_count = (std::numeric_limits<std::uint64_t>::max() - header_size) /
                                    kReloadBytesPerParticle;
    if (count > max_count)
        throw InputError(what + " is corrupt: it declares " + std::to_string(count) +
                         " particles, more than any file can hold (file has " + std::to_string(actual) + " bytes)");
    const std::uint64_t expected = header_size + count * kReloadBytesPerParticle;
    if (actual != expected)
        throw InputError(what + (actual < expected ? " is truncated" : " has trailing data") + ": expected " +
                         std::to_string(expected) + " bytes for " + std::to_string(count) + " particles, found " +
                         std::to_string(actual) + " bytes");

    // Decode into scratch storage so that a bad value leaves the particles untouched.
    ParticleVariable<Vecd> positions(count, Vecd::Zero());
    ParticleVariable<Real> volumes(count, 0.0);
    std::vector<unsigned char> chunk;
    std::uint64_t value_index = 0;
    const std::uint64_t position_values = count * Dimensions;
    std::uint64_t remaining = expected - header_size;
    while (remaining > 0)
    {
        const std::size_t size = static_cast<std::size_t>(std::min<std::uint64_t>(remaining, kBufferSize));
        chunk.resize(size);
        in.read(reinterpret_cast<char *>(chunk.data()), static_cast<std::streamsize>(size));
        if (in.gcount() != static_cast<std::streamsize>(size))
            throw InputError(what + " is truncated: expected " + std::to_string(expected) +
                             " bytes, could read only " +
                             std::to_string(expected - remaining + static_cast<std::uint64_t>(in.gcount())));
        remaining -= size;
        for (std::size_t byte = 0; byte < size; byte += 8, ++value_index)
        {
            const Real value = decodeReal(chunk.data() + byte);
            const bool is_position = value_index < position_values;
            const std::uint64_t particle = is_position ? value_index / Dimensions : value_index - position_values;
            if (!std::isfinite(value))
                throw InputError(what + ": particle " + std::to_string(particle) + " has a " +
                                 (std::isnan(value) ? "NaN" : "infinite") + " " +
                                 (is_position ? std::string("position ") + kAxisNames[value_index % Dimensions]
                                              : std::string("volume")));
            if (is_position)
                positions[particle][value_index % Dimensions] = value;
            else
                volumes[particle] = value;
        }
    }

    particles.resize(count);
    particles.positions().swap(positions);
    particles.volumes().swap(volumes);
    if (identity_read)
        *identity_read = identity;
}
} // namespace bodyfit
