// Reload files (particle_output.h's format, versions 1 and 2) through reloadParticles, as
// `--reload` reads them: a body "block" of a box shape in the domain [-1, 1]^3 at dx 0.1 (the seeds'
// identity), then the body's cell-linked list over whatever particles were accepted.
#include "bodyfit_error.h"
#include "box_shape.h"
#include "fuzz_input_file.h"
#include "level_set_shape.h"
#include "particle_reload.h"
#include "sph_system.h"

#include <memory>

using namespace bodyfit;

namespace
{
struct Block
{
    Block()
        : system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), 0.1),
          body(system, "block",
               std::make_shared<LevelSetShape>(
                   std::make_shared<BoxShape>("box", Vecd::Constant(-0.5), Vecd::Constant(0.5)), 0.1))
    {
    }
    SPHSystem system;
    SPHBody body;
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static Block block; // built once: the level set is the costly part and never changes
    const std::string path = bodyfit_fuzz::writeInputFile(data, size, ".reload");
    try
    {
        reloadParticles(block.body, path);
        block.body.updateCellLinkedList();
    }
    catch (const InputError &)
    {
    }
    return 0;
}
