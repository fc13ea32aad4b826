// Particles as an H5Part file (HDF5), which ParaView's H5Part reader, h5py and other particle codes
// open without a converter. The file is whole or absent: it is written under a temporary name
// beside the target and renamed when HDF5 has closed it. HDF5 stays out of this header (the
// library links it privately).
#pragma once

#include "base_particles.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bodyfit
{
/** H5Part layout, one step:
 *    /                  string attribute "Origin" ("bodyfit")
 *    /Step#0            group; float64 attribute "TimeValue" (time_value; ParaView's time)
 *    /Step#0/x, y, z    1-D float64 datasets of N values, the positions (z = 0 in 2-D)
 *    /Step#0/Volume     the Volume variable, always
 *    /Step#0/<name>     every other Real variable that particles.isOutput names
 *    /Step#0/<name>_x, <name>_y, <name>_z   every Vecd variable (except Position) that
 *                       particles.isOutput names, z components 0 in 2-D as in the VTP and CSV files
 *    /Step#0/<name>     every int variable that particles.isOutput names, as 1-D int32
 *  in that order, each kind in registration order; each dataset in chunks with HDF5's Fletcher-32
 *  checksum, so that every HDF5 reader refuses data changed after it was written; the group tracks creation order, so h5py and
 *  readH5PartStep list the datasets in it. A '/' in a variable name (HDF5's path separator) is
 *  written as '_', with a numeric suffix where two names would clash. Throws InputError naming the
 *  file if it cannot be written; no partial file is left. */
void writeParticlesH5Part(const std::string &path, const BaseParticles &particles, double time_value = 0.0);

/** One 1-D numeric dataset of a step: floating-point data read as float64, integers as int64. */
struct H5PartColumn
{
    std::string name;
    bool is_integer = false;
    std::vector<double> reals;          // when !is_integer
    std::vector<std::int64_t> integers; // when is_integer
};

/** The datasets of one step of an H5Part file. */
struct H5PartStep
{
    std::size_t particles = 0;
    bool has_time = false; // the step has a scalar float64 "TimeValue" attribute
    double time = 0.0;
    /** In creation order where the file tracks it (files from writeParticlesH5Part do), else in
     *  name order. */
    std::vector<H5PartColumn> columns;
    /** The column of that name, or nullptr. */
    const H5PartColumn *find(const std::string &name) const;
};

/** Reads every 1-D numeric dataset of group "Step#<step>" (other objects there are skipped). Throws
 *  InputError naming the file for a missing, empty, non-HDF5, truncated or corrupt file, a file
 *  without that step, datasets of different lengths, and lengths that the file (for data stored
 *  unchunked) or the memory available cannot hold, checked before anything is allocated. */
H5PartStep readH5PartStep(const std::string &path, std::size_t step = 0);

/** Resizes particles to the count of Step#0 and fills Position (x, y and, in 3-D, z) and Volume,
 *  bit for bit, and every other registered Real, Vecd (name_x, name_y[, name_z]) and int variable
 *  whose datasets the file has; other registered variables follow resize(), datasets without a
 *  registered variable are ignored (readH5PartStep lists them). Throws InputError naming the file as
 *  readH5PartStep does, and for missing x/y/z/Volume, NaN or infinite positions or volumes, in 2-D
 *  a non-zero z, and integers that do not fit an int. On error the particles are left unchanged. */
void readParticlesH5Part(const std::string &path, BaseParticles &particles);
} // namespace bodyfit
