#include "particle_picture.h"
#include "atomic_file.h"
#include "bodyfit_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace bodyfit
{
namespace
{
constexpr Real kMargin = 40.0, kBar = 90.0; // pixels around the window, and for the colour bar

/** Blue (0) to red (1) through white, a diverging scale that reads in print. */
std::string colourAt(Real s)
{
    s = std::clamp(s, Real(0), Real(1));
    const Real r = s < 0.5 ? 2.0 * s : 1.0, b = s < 0.5 ? 1.0 : 2.0 * (1.0 - s), g = 1.0 - std::abs(2.0 * s - 1.0);
    char text[8];
    std::snprintf(text, sizeof(text), "#%02x%02x%02x", int(std::lround(40 + 215 * r)), int(std::lround(40 + 215 * g)),
                  int(std::lround(40 + 215 * b)));
    return text;
}

template <typename T>
Real magnitude(const T &value)
{
    if constexpr (std::is_arithmetic_v<T>)
        return value;
    else
        return value.norm();
}
} // namespace

ParticlePicture::ParticlePicture(const std::string &title, const Vecd &lower, const Vecd &upper, Real width, Real z_plane)
    : title_(title), lower_(lower), upper_(upper), z_plane_(z_plane)
{
    if (!(upper[0] > lower[0]) || !(upper[1] > lower[1]) || !(width > 0.0) || !std::isfinite(width))
        throw InputError("particle picture '" + title + "': the window and the width must not be empty");
    scale_ = width / (upper[0] - lower[0]);
}

bool ParticlePicture::visible(const Vecd &p) const
{
    return p[0] >= lower_[0] && p[0] <= upper_[0] && p[1] >= lower_[1] && p[1] <= upper_[1];
}

void ParticlePicture::dot(const Vecd &p, Real dx, const std::string &colour)
{
    std::ostringstream out;
    out.precision(6);
    out << "<circle cx=\"" << kMargin + (p[0] - lower_[0]) * scale_ << "\" cy=\"" << kMargin + (upper_[1] - p[1]) * scale_
        << "\" r=\"" << 0.5 * dx * scale_ << "\" fill=\"" << colour << "\"/>\n";
    dots_ += out.str();
}

void ParticlePicture::addColoured(const SPHBody &body, const std::string &variable, Real low, Real high, const std::string &label)
{
    if (!(high > low))
        throw InputError("particle picture '" + title_ + "': the colour range of '" + variable + "' is empty");
    low_ = low, high_ = high, label_ = label, has_scale_ = true;
    const BaseParticles &particles = body.particles();
    const auto draw = [&](const auto &values) {
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const Vecd &p = particles.positions()[i];
            if (visible(p) && (Dimensions == 2 || std::abs(p[Dimensions - 1] - z_plane_) <= 0.5 * body.dx()))
                dot(p, body.dx(), colourAt((magnitude(values[i]) - low) / (high - low)));
        }
    };
    const auto &vectors = particles.variableNames<Vecd>();
    if (std::find(vectors.begin(), vectors.end(), variable) != vectors.end())
        draw(particles.getVariable<Vecd>(variable, "ParticlePicture"));
    else
        draw(particles.getVariable<Real>(variable, "ParticlePicture"));
}

void ParticlePicture::addPlain(const SPHBody &body, const std::string &colour)
{
    for (const Vecd &p : body.particles().positions())
        if (visible(p) && (Dimensions == 2 || std::abs(p[Dimensions - 1] - z_plane_) <= 0.5 * body.dx()))
            dot(p, body.dx(), colour);
}

void ParticlePicture::write(const std::string &path) const
{
    const Real w = (upper_[0] - lower_[0]) * scale_, h = (upper_[1] - lower_[1]) * scale_;
    AtomicFileWriter file(path);
    std::ostream &out = file.stream();
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w + 2 * kMargin + kBar << "\" height=\"" << h + 2 * kMargin
        << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" << kMargin << "\" y=\"" << 0.6 * kMargin
        << "\" font-family=\"sans-serif\" font-size=\"14\">" << title_ << "</text>\n"
        << dots_;
    if (has_scale_)
    {
        const Real x = w + kMargin + 20.0;
        for (int k = 0; k < 20; ++k)
            out << "<rect x=\"" << x << "\" y=\"" << kMargin + h * (19 - k) / 20.0 << "\" width=\"14\" height=\"" << h / 20.0 + 0.5
                << "\" fill=\"" << colourAt((k + 0.5) / 20.0) << "\"/>\n";
        out << "<text x=\"" << x + 18 << "\" y=\"" << kMargin + 10 << "\" font-family=\"sans-serif\" font-size=\"11\">" << high_
            << "</text>\n<text x=\"" << x + 18 << "\" y=\"" << kMargin + h << "\" font-family=\"sans-serif\" font-size=\"11\">" << low_
            << "</text>\n<text x=\"" << x << "\" y=\"" << kMargin + h + 20 << "\" font-family=\"sans-serif\" font-size=\"11\">"
            << label_ << "</text>\n";
    }
    out << "</svg>\n";
    file.commit();
}
} // namespace bodyfit
