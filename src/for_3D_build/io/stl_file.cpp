#include "stl_file.h"
#include "atomic_file.h"
#include "bodyfit_error.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string_view>
#include <system_error>
#include <unordered_map>

namespace bodyfit
{
namespace
{
constexpr std::size_t binary_header_bytes = 80;
constexpr std::size_t binary_preamble_bytes = 84; // header + uint32 triangle count
constexpr std::size_t binary_triangle_bytes = 50; // normal, 3 corners, uint16 attribute

std::string readWholeFile(const std::string &path)
{
    std::error_code error;
    const bool exists = std::filesystem::exists(path, error);
    if (error)
        throw InputError("cannot access STL file '" + path + "': " + error.message());
    if (!exists)
        throw InputError("STL file '" + path + "' does not exist");
    if (std::filesystem::is_directory(path, error))
        throw InputError("STL file '" + path + "' is a directory, not a file");

    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError("cannot open STL file '" + path + "' for reading (permissions?)");
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size < 0 || !in)
        throw InputError("cannot determine the size of STL file '" + path + "'");
    // One read for the whole file: per-triangle stream reads are the slow part of STL loading.
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.read(bytes.data(), size);
    if (in.gcount() != size)
        throw InputError("reading STL file '" + path + "' failed after " + std::to_string(in.gcount()) +
                         " of " + std::to_string(size) + " bytes");
    return bytes;
}

std::uint32_t readUint32LittleEndian(const char *at)
{
    const auto *b = reinterpret_cast<const unsigned char *>(at);
    return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
           static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float readFloatLittleEndian(const char *at)
{
    const std::uint32_t bits = readUint32LittleEndian(at);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

void writeUint32LittleEndian(char *at, std::uint32_t value)
{
    for (int i = 0; i < 4; ++i)
        at[i] = static_cast<char>((value >> (8 * i)) & 0xffu);
}

void writeFloatLittleEndian(char *at, float value)
{
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    writeUint32LittleEndian(at, bits);
}

// Control bytes other than whitespace never occur in ASCII STL; a binary file always has some,
// at the latest in its triangle count (any count below 2^24 has a zero byte).
bool looksLikeText(const std::string &bytes)
{
    return std::none_of(bytes.begin(), bytes.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u == 0x7f || (u < 0x20 && u != '\t' && u != '\n' && u != '\r' && u != '\v' && u != '\f');
    });
}

using Corners = std::array<Vec3d, 3>;

bool allFinite(const Corners &corners)
{
    return std::all_of(corners.begin(), corners.end(), [](const Vec3d &p) { return p.allFinite(); });
}

/** Merges corners with bit-identical coordinates into one vertex while triangles are added. */
class VertexWelder
{
  public:
    VertexWelder(SurfaceMesh &mesh, std::size_t expected_triangles) : mesh_(mesh)
    {
        // A closed surface has about half as many vertices as triangles.
        index_of_.reserve(expected_triangles / 2 + 16);
        mesh_.vertices.reserve(expected_triangles / 2 + 16);
        mesh_.triangles.reserve(expected_triangles);
    }

    void addTriangle(const Corners &corners, const std::string &path)
    {
        const std::array<int, 3> triangle = {indexOf(corners[0], path), indexOf(corners[1], path),
                                             indexOf(corners[2], path)};
        if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[2] == triangle[0])
            ++mesh_.dropped_degenerate_triangles;
        else
            mesh_.triangles.push_back(triangle);
    }

  private:
    struct Key
    {
        std::uint64_t bits[3];
        bool operator==(const Key &other) const
        {
            return bits[0] == other.bits[0] && bits[1] == other.bits[1] && bits[2] == other.bits[2];
        }
    };
    struct KeyHash
    {
        static std::uint64_t mix(std::uint64_t x) // splitmix64 finaliser: spreads float bits well
        {
            x ^= x >> 30;
            x *= 0xbf58476d1ce4e5b9ull;
            x ^= x >> 27;
            x *= 0x94d049bb133111ebull;
            return x ^ (x >> 31);
        }
        std::size_t operator()(const Key &key) const
        {
            return static_cast<std::size_t>(mix(mix(mix(key.bits[0]) ^ key.bits[1]) ^ key.bits[2]));
        }
    };

    int indexOf(const Vec3d &point, const std::string &path)
    {
        Key key;
        for (int axis = 0; axis < 3; ++axis)
        {
            // -0 and +0 are the same place; keeping them apart would open a crack in the surface.
            const double coordinate = point[axis] == 0.0 ? 0.0 : point[axis];
            std::memcpy(&key.bits[axis], &coordinate, sizeof coordinate);
        }
        const auto [entry, inserted] = index_of_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
        if (inserted)
        {
            if (mesh_.vertices.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max()))
                throw InputError("STL file '" + path + "' has more distinct vertices than an int can index");
            mesh_.vertices.push_back(point);
        }
        return entry->second;
    }

    SurfaceMesh &mesh_;
    std::unordered_map<Key, int, KeyHash> index_of_;
};

void throwNonFinite(const std::string &path, std::size_t triangle_number, const std::string &where)
{
    throw InputError("STL file '" + path + "': triangle " + std::to_string(triangle_number) +
                     " (counting from 1)" + where + " has a NaN or infinite coordinate");
}

SurfaceMesh parseBinary(const std::string &bytes, std::size_t triangle_count, const std::string &path)
{
    SurfaceMesh mesh;
    VertexWelder welder(mesh, triangle_count);
    const char *record = bytes.data() + binary_preamble_bytes;
    for (std::size_t t = 0; t < triangle_count; ++t, record += binary_triangle_bytes)
    {
        Corners corners;
        for (int corner = 0; corner < 3; ++corner)
            for (int axis = 0; axis < 3; ++axis)
                corners[corner][axis] = readFloatLittleEndian(record + 12 + 12 * corner + 4 * axis);
        if (!allFinite(corners))
            throwNonFinite(path, t + 1, "");
        welder.addTriangle(corners, path);
    }
    return mesh;
}

/** Token-by-token reader of "solid ... facet normal ... outer loop vertex x3 ... endsolid". */
class AsciiStlParser
{
  public:
    AsciiStlParser(const std::string &text, const std::string &path) : text_(text), path_(path) {}

    SurfaceMesh parse()
    {
        SurfaceMesh mesh;
        // ~250 bytes per facet in typical exporter output.
        VertexWelder welder(mesh, text_.size() / 250);
        if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0)
            position_ = 3; // UTF-8 byte order mark written by some editors
        std::string_view token = nextToken();
        if (token.empty())
            fail("the file is empty (or only whitespace), not an STL file");
        if (!isKeyword(token, "solid"))
            fail("expected 'solid' at the start of an ASCII STL file but found '" + printable(token) +
                 "' (the file is neither valid ASCII STL nor binary STL of the size its header gives)");
        skipRestOfLine(); // the solid's name
        std::size_t triangle_number = 0;
        while (true)
        {
            token = nextToken();
            if (isKeyword(token, "facet"))
            {
                const std::size_t facet_line = token_line_;
                expectKeyword("normal");
                for (int axis = 0; axis < 3; ++axis)
                    readNumber(); // recomputed from the corners where needed, so not kept
                expectKeyword("outer");
                expectKeyword("loop");
                Corners corners;
                for (int corner = 0; corner < 3; ++corner)
                {
                    expectKeyword("vertex");
                    for (int axis = 0; axis < 3; ++axis)
                        corners[corner][axis] = readNumber();
                }
                expectKeyword("endloop");
                expectKeyword("endfacet");
                ++triangle_number;
                if (!allFinite(corners))
                    throwNonFinite(path_, triangle_number, " at line " + std::to_string(facet_line));
                welder.addTriangle(corners, path_);
            }
            else if (isKeyword(token, "endsolid"))
            {
                skipRestOfLine();
                token = nextToken();
                if (token.empty())
                    break;
                // Some exporters write several solids into one file.
                if (!isKeyword(token, "solid"))
                    fail("expected 'solid' or the end of the file after 'endsolid' but found '" +
                         printable(token) + "'");
                skipRestOfLine();
            }
            else if (token.empty())
                fail("unexpected end of file: 'endsolid' is missing (truncated file?)");
            else
                fail("expected 'facet' or 'endsolid' but found '" + printable(token) + "'");
        }
        return mesh;
    }

  private:
    [[noreturn]] void fail(const std::string &problem) const
    {
        throw InputError("ASCII STL file '" + path_ + "', line " + std::to_string(token_line_) + ": " + problem);
    }

    // Not std::isspace: its locale lookup per byte dominated the parse time.
    static bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

    std::string_view nextToken()
    {
        while (position_ < text_.size() && isSpace(text_[position_]))
            if (text_[position_++] == '\n')
                ++line_;
        token_line_ = line_;
        const std::size_t start = position_;
        while (position_ < text_.size() && !isSpace(text_[position_]))
            ++position_;
        return std::string_view(text_).substr(start, position_ - start);
    }

    void skipRestOfLine()
    {
        while (position_ < text_.size() && text_[position_] != '\n')
            ++position_;
    }

    // Keywords are matched without regard to case: some exporters write "FACET NORMAL".
    static bool isKeyword(std::string_view token, std::string_view keyword)
    {
        return token.size() == keyword.size() &&
               std::equal(token.begin(), token.end(), keyword.begin(), [](char a, char b) {
                   return std::tolower(static_cast<unsigned char>(a)) == b;
               });
    }

    void expectKeyword(std::string_view keyword)
    {
        const std::string_view token = nextToken();
        if (token.empty())
            fail("unexpected end of file where '" + std::string(keyword) + "' was expected (truncated file?)");
        if (!isKeyword(token, keyword))
            fail("expected '" + std::string(keyword) + "' but found '" + printable(token) + "'");
    }

    double readNumber()
    {
        std::string_view token = nextToken();
        if (token.empty())
            fail("unexpected end of file where a number was expected (truncated file?)");
        const std::string_view number = token.front() == '+' ? token.substr(1) : token;
        double value = 0.0;
        // from_chars: locale-independent and much faster than streams.
        const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
        if (error == std::errc::result_out_of_range)
            fail("number '" + printable(token) + "' is out of range");
        if (error != std::errc() || end != number.data() + number.size() || number.empty())
            fail("expected a number but found '" + printable(token) + "'");
        return value;
    }

    static std::string printable(std::string_view token)
    {
        constexpr std::size_t max_shown = 40;
        std::string shown(token.substr(0, max_shown));
        for (char &c : shown)
            if (!std::isprint(static_cast<unsigned char>(c)))
                c = '?';
        return token.size() > max_shown ? shown + "..." : shown;
    }

    const std::string &text_;
    const std::string &path_;
    std::size_t position_ = 0;
    std::size_t line_ = 1;
    std::size_t token_line_ = 1;
};

void checkNotEmpty(const SurfaceMesh &mesh, const std::string &path)
{
    if (!mesh.triangles.empty())
        return;
    if (mesh.dropped_degenerate_triangles == 0)
        throw InputError("STL file '" + path + "' is an empty mesh: it has no triangles");
    throw InputError("STL file '" + path + "' is an empty mesh: all " +
                     std::to_string(mesh.dropped_degenerate_triangles) + " triangles are degenerate");
}
} // namespace

SurfaceMesh readStlFile(const std::string &path)
{
    const std::string bytes = readWholeFile(path);
    std::uint64_t triangle_count = 0;
    std::uint64_t expected_bytes = 0;
    if (bytes.size() >= binary_preamble_bytes)
    {
        triangle_count = readUint32LittleEndian(bytes.data() + binary_header_bytes);
        expected_bytes = binary_preamble_bytes + binary_triangle_bytes * triangle_count;
        // The size test comes first: many binary exporters start the header with "solid".
        if (bytes.size() == expected_bytes)
        {
            SurfaceMesh mesh = parseBinary(bytes, static_cast<std::size_t>(triangle_count), path);
            checkNotEmpty(mesh, path);
            return mesh;
        }
    }
    if (looksLikeText(bytes))
    {
        SurfaceMesh mesh = AsciiStlParser(bytes, path).parse();
        checkNotEmpty(mesh, path);
        return mesh;
    }
    if (bytes.size() < binary_preamble_bytes)
        throw InputError("STL file '" + path + "' has only " + std::to_string(bytes.size()) +
                         " bytes: too short for binary STL (at least 84 bytes) and not ASCII STL");
    throw InputError("binary STL file '" + path + "' is truncated or corrupt (wrong size): its header gives " +
                     std::to_string(triangle_count) + " triangles, so expected " +
                     std::to_string(expected_bytes) + " bytes, but the file has " +
                     std::to_string(bytes.size()) + " bytes");
}

void writeBinaryStlFile(const std::string &path, const SurfaceMesh &mesh, const std::string &header_text)
{
    const std::size_t triangle_count = mesh.triangles.size();
    if (triangle_count > std::numeric_limits<std::uint32_t>::max())
        throw InputError("cannot write '" + path + "': " + std::to_string(triangle_count) +
                         " triangles exceed the binary STL limit of 2^32 - 1");

    // Built in memory and written in one call; the header is space-padded so it reads as text.
    std::string buffer(binary_preamble_bytes + binary_triangle_bytes * triangle_count, '\0');
    std::fill_n(buffer.begin(), binary_header_bytes, ' ');
    std::copy_n(header_text.begin(), std::min(header_text.size(), binary_header_bytes), buffer.begin());
    writeUint32LittleEndian(&buffer[binary_header_bytes], static_cast<std::uint32_t>(triangle_count));

    const std::size_t vertex_count = mesh.vertices.size();
    constexpr double largest_float = std::numeric_limits<float>::max();
    char *record = &buffer[binary_preamble_bytes];
    for (std::size_t t = 0; t < triangle_count; ++t, record += binary_triangle_bytes)
    {
        // Plain scalar arithmetic throughout: the bytes must not depend on how Eigen vectorises.
        float corners[3][3];
        for (int corner = 0; corner < 3; ++corner)
        {
            const int index = mesh.triangles[t][corner];
            if (index < 0 || static_cast<std::size_t>(index) >= vertex_count)
                throw InputError("cannot write '" + path + "': triangles[" + std::to_string(t) + "]" +
                                 " refers to vertex " + std::to_string(index) + " but there are " +
                                 std::to_string(vertex_count) + " vertices");
            for (int axis = 0; axis < 3; ++axis)
            {
                const double coordinate = mesh.vertices[index][axis];
                // Converting a double beyond float range is undefined behaviour, so reject it first.
                if (!std::isfinite(coordinate) || std::abs(coordinate) > largest_float)
                    throw InputError("cannot write '" + path + "': vertex " + std::to_string(index) +
                                     " is not finite or too large for float32");
                corners[corner][axis] = static_cast<float>(coordinate);
            }
        }
        // From the double vertices, not the float corners: GCC 12's SLP vectoriser can drop a
        // float -> double widening after a narrowing, which would make the bytes depend on -O level.
        const Vec3d &a = mesh.vertices[mesh.triangles[t][0]];
        const Vec3d &b = mesh.vertices[mesh.triangles[t][1]];
        const Vec3d &c = mesh.vertices[mesh.triangles[t][2]];
        const double edge_ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double edge_ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        // Explicit fma: the same bytes whether or not the compiler would fuse a*b-c*d by itself.
        double normal[3] = {std::fma(edge_ab[1], edge_ac[2], -(edge_ab[2] * edge_ac[1])),
                            std::fma(edge_ab[2], edge_ac[0], -(edge_ab[0] * edge_ac[2])),
                            std::fma(edge_ab[0], edge_ac[1], -(edge_ab[1] * edge_ac[0]))};
        const double length =
            std::sqrt(std::fma(normal[0], normal[0], std::fma(normal[1], normal[1], normal[2] * normal[2])));
        for (double &component : normal)
            component = length > 0.0 ? component / length : 0.0;

        for (int axis = 0; axis < 3; ++axis)
            writeFloatLittleEndian(record + 4 * axis, static_cast<float>(normal[axis]));
        for (int corner = 0; corner < 3; ++corner)
            for (int axis = 0; axis < 3; ++axis)
                writeFloatLittleEndian(record + 12 + 12 * corner + 4 * axis, corners[corner][axis]);
        // The trailing 2-byte attribute stays zero.
    }

    AtomicFileWriter writer(path);
    writer.stream().write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    writer.commit();
}
} // namespace bodyfit
