// A picture of particles in the x-y plane as SVG, each a dot of its spacing's size: a fluid body
// coloured by a Real or Vecd variable (a Vecd by its length: the speed) on a blue-to-red scale with
// its colour bar, solid bodies in grey. In 3-D, the particles within half a spacing of a plane
// z = const. A free surface coloured by speed, as papers show a wave tank.
#pragma once

#include "sph_body.h"

#include <string>
#include <vector>

namespace bodyfit
{
class ParticlePicture
{
  public:
    /** The window [lower, upper] of the x-y plane, drawn `width` pixels wide; in 3-D only the
     *  particles with |z - z_plane| <= dx / 2. Throws InputError for an empty window. */
    ParticlePicture(const std::string &title, const Vecd &lower, const Vecd &upper, Real width, Real z_plane = 0.0);

    /** A body coloured by `variable` over [low, high] (values outside are clamped). */
    void addColoured(const SPHBody &body, const std::string &variable, Real low, Real high, const std::string &label);
    /** A body in one colour. */
    void addPlain(const SPHBody &body, const std::string &colour = "#9a9a9a");
    /** Writes the picture (through AtomicFileWriter). */
    void write(const std::string &path) const;

  private:
    bool visible(const Vecd &p) const;
    void dot(const Vecd &p, Real dx, const std::string &colour);

    std::string title_, label_;
    Vecd lower_, upper_;
    Real scale_, z_plane_, low_ = 0.0, high_ = 0.0;
    bool has_scale_ = false;
    std::string dots_;
};
} // namespace bodyfit
