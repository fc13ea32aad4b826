#include "particle_ply.h"
#include "atomic_file.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <vector>

namespace bodyfit
{
namespace
{
static_assert(sizeof(Real) == 8 && std::numeric_limits<Real>::is_iec559, "PLY output writes Real as float64");

constexpr std::size_t kPlyBufferSize = 1 << 20;

std::string plyName(const std::string &name)
{
    std::string result = name.empty() ? std::string("unnamed") : name;
    for (char &c : result)
    {
        const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
        if (!plain)
            c = '_';
    }
    return result;
}

void appendLittleEndian(std::vector<char> &buffer, Real value)
{
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    for (int i = 0; i < 8; ++i)
        buffer.push_back(static_cast<char>((bits >> (8 * i)) & 0xffu));
}
} // namespace

void writeParticlesPly(const std::string &path, const BaseParticles &particles)
{
    // Property names: fixed ones first, then the other Real variables made unique.
    std::set<std::string> used = {"x", "y", "z", "volume"};
    std::vector<std::string> property_names;
    std::vector<const ParticleVariable<Real> *> reals;
    for (const std::string &name : particles.realVariableNames())
    {
        if (name == "Volume")
            continue;
        std::string candidate = plyName(name);
        for (int suffix = 1; used.count(candidate); ++suffix)
            candidate = plyName(name) + "_" + std::to_string(suffix);
        used.insert(candidate);
        property_names.push_back(candidate);
        reals.push_back(&particles.getVariable<Real>(name));
    }

    AtomicFileWriter file(path);
    std::ostream &out = file.stream();
    out << "ply\n"
        << "format binary_little_endian 1.0\n"
        << "comment bodyfit particles: position, volume and the Real particle variables\n"
        << "element vertex " << particles.size() << "\n"
        << "property double x\n"
        << "property double y\n"
        << "property double z\n"
        << "property double volume\n";
    for (const std::string &name : property_names)
        out << "property double " << name << "\n";
    out << "end_header\n";

    const auto &positions = particles.positions();
    const auto &volumes = particles.volumes();
    std::vector<char> buffer;
    buffer.reserve(kPlyBufferSize + 8 * (4 + reals.size()));
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        for (int d = 0; d < 3; ++d)
            appendLittleEndian(buffer, d < Dimensions ? positions[i][d] : Real(0));
        appendLittleEndian(buffer, volumes[i]);
        for (const auto *variable : reals)
            appendLittleEndian(buffer, (*variable)[i]);
        if (buffer.size() >= kPlyBufferSize)
        {
            out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
            buffer.clear();
        }
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    file.commit();
}
} // namespace bodyfit
