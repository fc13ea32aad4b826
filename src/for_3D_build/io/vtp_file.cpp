#include "vtp_file.h"
#include "bodyfit_error.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace bodyfit
{
namespace
{
struct XmlTag
{
    std::string name;
    std::map<std::string, std::string> attributes;
    bool closing = false;      // </name>
    bool self_closing = false; // <name ... />
    std::size_t offset = 0;    // of its '<'
    std::size_t end = 0;       // past its '>'
};

/** Walks the elements of an XML text in order, skipping declarations, comments and doctype. */
class XmlScanner
{
  public:
    XmlScanner(const std::string &text, const std::string &path) : text_(text), what_("VTP file '" + path + "': ") {}

    /** The next element tag; false at the end of the text. */
    bool next(XmlTag &tag)
    {
        while (true)
        {
            const std::size_t at = text_.find('<', position_);
            if (at == std::string::npos)
                return false;
            if (text_.compare(at, 4, "<!--") == 0)
                position_ = after(at, "-->", "comment");
            else if (text_.compare(at, 2, "<?") == 0)
                position_ = after(at, "?>", "declaration");
            else if (text_.compare(at, 2, "<!") == 0)
                position_ = after(at, ">", "markup declaration");
            else
            {
                readTag(at, tag);
                position_ = tag.end;
                return true;
            }
        }
    }
    /** The text from the scanner's position to the next '<'. */
    std::string textUpToNextTag() const
    {
        const std::size_t at = text_.find('<', position_);
        if (at == std::string::npos)
            fail(position_, "data that never ends in a closing tag");
        return text_.substr(position_, at - position_);
    }
    [[noreturn]] void fail(std::size_t offset, const std::string &problem) const
    {
        throw InputError(what_ + problem + " (at offset " + std::to_string(offset) + ")");
    }

  private:
    std::size_t after(std::size_t opened, const char *end, const char *construct) const
    {
        const std::size_t at = text_.find(end, opened + 2);
        if (at == std::string::npos)
            fail(opened, std::string("a ") + construct + " that never closes");
        return at + std::char_traits<char>::length(end);
    }
    static bool nameChar(char c, bool first)
    {
        const unsigned char u = static_cast<unsigned char>(c);
        return std::isalpha(u) || c == '_' || c == ':' || (!first && (std::isdigit(u) || c == '-' || c == '.'));
    }
    std::size_t readName(std::size_t at, std::string &name) const
    {
        const std::size_t begin = at;
        while (at < text_.size() && nameChar(text_[at], at == begin))
            ++at;
        if (at == begin)
            fail(begin, "a tag without a name");
        name = text_.substr(begin, at - begin);
        return at;
    }
    std::size_t skipBlanks(std::size_t at) const
    {
        while (at < text_.size() && std::isspace(static_cast<unsigned char>(text_[at])))
            ++at;
        return at;
    }
    void readTag(std::size_t at, XmlTag &tag) const
    {
        tag = XmlTag();
        tag.offset = at;
        std::size_t i = at + 1;
        if (i < text_.size() && text_[i] == '/')
        {
            tag.closing = true;
            ++i;
        }
        i = readName(i, tag.name);
        while (true)
        {
            i = skipBlanks(i);
            if (i >= text_.size())
                fail(at, "a tag that never closes");
            if (text_[i] == '>')
                break;
            if (!tag.closing && text_.compare(i, 2, "/>") == 0)
            {
                tag.self_closing = true;
                ++i;
                break;
            }
            if (tag.closing)
                fail(i, "a closing tag with attributes");
            std::string key;
            i = skipBlanks(readName(i, key));
            if (i >= text_.size() || text_[i] != '=')
                fail(i, "attribute '" + key + "' without '='");
            i = skipBlanks(i + 1);
            if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\''))
                fail(i, "attribute '" + key + "' without a quoted value");
            const std::size_t close = text_.find(text_[i], i + 1);
            if (close == std::string::npos)
                fail(i, "a quoted value that never closes");
            const std::string value = text_.substr(i + 1, close - i - 1);
            if (value.find('<') != std::string::npos)
                fail(i, "a '<' in the value of attribute '" + key + "'");
            tag.attributes[key] = value;
            i = close + 1;
        }
        tag.end = i + 1;
    }

    const std::string &text_;
    std::string what_;
    std::size_t position_ = 0;
};

std::string attribute(const XmlTag &tag, const std::string &key)
{
    const auto found = tag.attributes.find(key);
    return found == tag.attributes.end() ? std::string() : found->second;
}

/** The numbers of an ASCII data array. */
template <typename Number>
std::vector<Number> parseNumbers(const std::string &data, const XmlScanner &scanner, std::size_t offset)
{
    std::vector<Number> values;
    const char *p = data.c_str();
    const char *end = p + data.size();
    while (true)
    {
        while (p < end && std::isspace(static_cast<unsigned char>(*p)))
            ++p;
        if (p >= end)
            break;
        char *stop = nullptr;
        errno = 0;
        const double value = std::strtod(p, &stop);
        if (stop == p)
            scanner.fail(offset, "a data array holding something that is not a number");
        if (!std::isfinite(value) || errno == ERANGE)
            scanner.fail(offset, "a NaN, infinite or out-of-range number in a data array");
        if constexpr (std::is_integral_v<Number>)
        {
            if (value != std::floor(value) || std::abs(value) > 2.0e9)
                scanner.fail(offset, "a connectivity or offset that is not an integer index");
            values.push_back(static_cast<Number>(value));
        }
        else
            values.push_back(value);
        p = stop;
    }
    return values;
}

struct Piece
{
    std::vector<double> points;
    std::vector<long> connectivity, offsets;
    std::string number_of_points, number_of_polys;
    std::size_t offset = 0;
};

void addPiece(const Piece &piece, SurfaceMesh &mesh, const XmlScanner &scanner)
{
    if (piece.points.size() % 3 != 0)
        scanner.fail(piece.offset, "a piece whose point coordinates are not in threes");
    const std::size_t points = piece.points.size() / 3;
    if (!piece.number_of_points.empty() && piece.number_of_points != std::to_string(points))
        scanner.fail(piece.offset, "a piece of NumberOfPoints=\"" + piece.number_of_points + "\" holding " +
                                       std::to_string(points) + " points");
    if (!piece.number_of_polys.empty() && piece.number_of_polys != std::to_string(piece.offsets.size()))
        scanner.fail(piece.offset, "a piece of NumberOfPolys=\"" + piece.number_of_polys + "\" holding " +
                                       std::to_string(piece.offsets.size()) + " polygon offsets");
    const int first_vertex = static_cast<int>(mesh.vertices.size());
    if (mesh.vertices.size() + points > std::size_t(2000000000))
        scanner.fail(piece.offset, "more vertices than bodyfit indexes");
    for (std::size_t v = 0; v < points; ++v)
        mesh.vertices.emplace_back(piece.points[3 * v], piece.points[3 * v + 1], piece.points[3 * v + 2]);
    long start = 0;
    for (const long stop : piece.offsets)
    {
        if (stop < start || stop > static_cast<long>(piece.connectivity.size()))
            scanner.fail(piece.offset, "polygon offsets that decrease or run past the connectivity");
        for (long k = start; k < stop; ++k)
            if (piece.connectivity[k] < 0 || piece.connectivity[k] >= static_cast<long>(points))
                scanner.fail(piece.offset, "a polygon corner " + std::to_string(piece.connectivity[k]) +
                                               " outside the piece's " + std::to_string(points) + " points");
        for (long k = start + 1; k + 1 < stop; ++k)
        {
            const std::array<int, 3> tri{first_vertex + int(piece.connectivity[start]), first_vertex + int(piece.connectivity[k]),
                                         first_vertex + int(piece.connectivity[k + 1])};
            if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
                ++mesh.dropped_degenerate_triangles;
            else
                mesh.triangles.push_back(tri);
        }
        start = stop;
    }
}
} // namespace

SurfaceMesh readVtpFile(const std::string &path)
{
    std::error_code error; // a name too long, a folder not searchable: said, not thrown
    if (!std::filesystem::exists(path, error))
        throw InputError("mesh file '" + path + "' " + (error ? "cannot be looked up: " + error.message() : "does not exist"));
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError("cannot open mesh file '" + path + "'");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    XmlScanner scanner(text, path);
    const auto nul = text.find('\0');
    if (nul != std::string::npos)
        scanner.fail(nul, "a NUL byte: bodyfit reads VTP files with ASCII data arrays");

    SurfaceMesh mesh;
    std::vector<std::string> open; // the enclosing elements
    Piece piece;
    bool saw_polydata = false;
    XmlTag tag;
    while (scanner.next(tag))
    {
        if (tag.closing)
        {
            if (open.empty() || open.back() != tag.name)
                scanner.fail(tag.offset, "a closing tag </" + tag.name + "> that matches no open element" +
                                             (open.empty() ? std::string() : " (<" + open.back() + "> is open)"));
            open.pop_back();
            if (tag.name == "Piece")
                addPiece(piece, mesh, scanner);
            continue;
        }
        if (open.empty() && tag.name == "VTKFile" && attribute(tag, "type") != "PolyData")
            scanner.fail(tag.offset, "a VTKFile of type '" + attribute(tag, "type") + "', not PolyData");
        saw_polydata = saw_polydata || tag.name == "PolyData";
        if (tag.name == "Piece")
        {
            piece = Piece();
            piece.offset = tag.offset;
            piece.number_of_points = attribute(tag, "NumberOfPoints");
            piece.number_of_polys = attribute(tag, "NumberOfPolys");
        }
        if (tag.name == "DataArray" && !open.empty() && (open.back() == "Points" || open.back() == "Polys"))
        {
            const std::string format = attribute(tag, "format");
            if (format != "ascii")
                scanner.fail(tag.offset, "a data array of format '" + format +
                                             "': bodyfit reads VTP files with ASCII data arrays");
            const std::string data = tag.self_closing ? std::string() : scanner.textUpToNextTag();
            if (open.back() == "Points")
            {
                const std::string components = attribute(tag, "NumberOfComponents");
                if (!components.empty() && components != "3")
                    scanner.fail(tag.offset, "points of " + components + " components, not 3");
                piece.points = parseNumbers<double>(data, scanner, tag.offset);
            }
            else if (attribute(tag, "Name") == "connectivity")
                piece.connectivity = parseNumbers<long>(data, scanner, tag.offset);
            else if (attribute(tag, "Name") == "offsets")
                piece.offsets = parseNumbers<long>(data, scanner, tag.offset);
        }
        if (!tag.self_closing)
        {
            if (open.size() >= 64)
                scanner.fail(tag.offset, "elements nested more than 64 deep");
            open.push_back(tag.name);
        }
    }
    if (!open.empty())
        scanner.fail(text.size(), "the file ends inside <" + open.back() + ">");
    if (!saw_polydata)
        throw InputError("VTP file '" + path + "' has no PolyData element");
    if (mesh.triangles.empty())
        throw InputError("mesh file '" + path + "' is an empty mesh: it has no triangles");
    return mesh;
}
} // namespace bodyfit
