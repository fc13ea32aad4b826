// The relaxation cases' switches for the parts of a step that go beyond the paper's Eq. 4 and 9,
// so that each can be turned off and its effect compared: one place for the options and their
// mapping onto RelaxationOptions.
#pragma once

#include "command_line.h"
#include "relaxation_step.h"

namespace bodyfit
{
class RelaxationSwitches
{
  public:
    /** Adds --no-level-set-correction, --no-close-range-repulsion and --one-sided-bounding. The
     *  switches are bound to this object, which must outlive the command line's parse. */
    void addTo(CommandLine &command_line)
    {
        namespace po = boost::program_options;
        command_line.addOptions()                                                                             //
            ("no-level-set-correction", po::bool_switch(&no_level_set_correction_), "relax by the particle sum alone") //
            ("no-close-range-repulsion", po::bool_switch(&no_close_range_repulsion_),
             "the kernel's push alone, as in Eq. 4") //
            ("one-sided-bounding", po::bool_switch(&one_sided_bounding_),
             "the paper's surface bounding, from above only: a surface-layer particle that sank below -dx/2 stays there");
    }

    /** The step's options with the switches given applied. */
    RelaxationOptions options() const
    {
        RelaxationOptions options;
        options.level_set_correction = !no_level_set_correction_;
        options.close_range_repulsion = !no_close_range_repulsion_;
        if (one_sided_bounding_)
            options.surface_layer_depth = 0.5;
        return options;
    }

  private:
    bool no_level_set_correction_ = false, no_close_range_repulsion_ = false, one_sided_bounding_ = false;
};
} // namespace bodyfit
