// What the OWSC case refuses before running, and what its --check asserts.
#pragma once

#include "owsc_analysis.h"
#include "owsc_geometry.h"

#include <iostream>
#include <map>

namespace owsc
{
struct RunFigures;

/** A wave the maker cannot make: a stroke that would pull the piston off the floor behind it,
 *  or a wave that breaks before the flap (Miche's steepness limit H = 0.142 L tanh(kh), and the
 *  depth limit H = 0.78 h, at the flap's depth), for the height linear theory gives the stroke. */
inline void requireMakeableWave(const OwscGeometry &g, const PistonWaveMaker &maker)
{
    const Real wave_height = maker.stroke() * maker.heightToStroke();
    const Real reach = g.piston_x - g.origin_x;
    if (0.5 * maker.stroke() > reach)
        throw InputError("wave maker: a stroke of " + std::to_string(maker.stroke()) + " m moves the piston " +
                         std::to_string(0.5 * maker.stroke()) + " m back, beyond the " + std::to_string(reach) +
                         " m of floor behind it");
    const Real h = g.depth - g.bed(g.flap_front);
    const Real k = waveNumber(maker.angularFrequency(), h, g.g), steepest = 0.142 * 2.0 * M_PI / k * std::tanh(k * h);
    if (wave_height > std::min(steepest, 0.78 * h))
        throw InputError("wave maker: waves " + std::to_string(wave_height) + " m high break before the flap (at its depth " +
                         std::to_string(h) + " m they break above " + std::to_string(std::min(steepest, 0.78 * h)) + " m)");
}
} // namespace owsc
