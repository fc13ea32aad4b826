#include "summary_json.h"

#include "body_generation.h"

#include <cstdio>

namespace bodyfit_cli
{
using namespace bodyfit;

void summaryLine(std::ostream &out, const std::string &name, const std::string &value)
{
    char text[64];
    std::snprintf(text, sizeof(text), "  %-30s ", name.c_str());
    out << text << value << "\n";
}

std::string vectorText(const Vecd &v)
{
    std::string text;
    for (int d = 0; d < Dimensions; ++d)
        text += (d ? " " : "") + formatG(v[d]);
    return text;
}

void jsonVector(JsonWriter &json, const std::string &name, const Vecd &v)
{
    json.key(name).beginArray();
    for (int d = 0; d < Dimensions; ++d)
        json.value(double(v[d]));
    json.endArray();
}

void jsonOptions(JsonWriter &json, const GenerateOptions &o)
{
    json.key("options").beginObject();
    json.member("dx", o.dx);
    json.member("scale", o.scale);
    json.key("translate").beginArray();
    for (double t : o.translation)
        json.value(t);
    json.endArray();
    json.key("steps"); // a tolerance stops the run, not a number of steps
    if (o.tolerance > 0.0)
        json.null();
    else
        json.value(o.steps);
    json.key("tolerance");
    if (o.tolerance > 0.0)
        json.value(o.tolerance);
    else
        json.null();
    json.member("seed", std::uint64_t(o.seed));
    json.member("perturbation", o.perturbation);
    json.member("smoothing_ratio", smoothingRatioOf(o));
    if (!o.severalBodies()) // several bodies have a refinement each
        json.member("refinement", o.refinement);
    if (o.up[0] != 0.0 || o.up[1] != 0.0 || o.up[2] != 0.0)
    {
        json.key("up").beginArray();
        for (double u : o.up)
            json.value(u);
        json.endArray();
    }
    json.member("threads", o.threads);
    json.member("out", o.output);
    json.key("format").beginArray();
    for (const auto &format : o.formats)
        json.value(format);
    json.endArray();
    json.endObject();
}

void jsonFileChecksums(JsonWriter &json, const std::vector<std::pair<std::string, FileChecksum>> &checksums)
{
    json.key("file_checksums").beginObject();
    for (const auto &[name, sum] : checksums)
    {
        json.key(name).beginObject();
        json.member("bytes", sum.bytes);
        json.member("fnv1a64", sum.hex());
        json.endObject();
    }
    json.endObject();
}
} // namespace bodyfit_cli
