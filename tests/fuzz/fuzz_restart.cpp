// Restart files through readRestartFile into a small system (a fluid block and a wall with the
// variables a fluid run registers). An input whose first byte is odd is read as it is (mostly
// refused by the hash); one whose first byte is even has the right hash appended to the rest, so
// that the parser behind the hash is fuzzed too.
#include "bodyfit_error.h"
#include "box_shape.h"
#include "fuzz_input_file.h"
#include "lattice_generator.h"
#include "level_set_shape.h"
#include "restart_file.h"
#include "sph_body.h"

#include <memory>
#include <vector>

using namespace bodyfit;

namespace
{
struct Tank
{
    Tank()
        : system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), 0.25),
          water(system, "Water", std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("box", Vecd::Constant(-0.5), Vecd::Constant(0.5)), 0.25)),
          wall(system, "Wall")
    {
        generateLatticeParticles(water);
        water.particles().registerVariable<Real>("Density", 1000.0);
        water.particles().registerVariable<Vecd>("Velocity", Vecd::Zero());
        water.particles().registerVariable<int>("Tag", 0);
        water.particles().registerVariable<Matd>("Correction", Matd::Identity());
        wall.particles().resize(2);
    }
    SPHSystem system;
    FluidBody water;
    SolidBody wall;
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static Tank tank;
    std::vector<char> bytes(data, data + size);
    if (size > 0 && data[0] % 2 == 0)
    {
        bytes.erase(bytes.begin());
        const std::uint64_t hash = restartFileHash(bytes.data(), bytes.size());
        for (int k = 0; k < 8; ++k)
            bytes.push_back(static_cast<char>((hash >> (8 * k)) & 0xffu));
    }
    const std::string path =
        bodyfit_fuzz::writeInputFile(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size(), ".restart");
    try
    {
        readRestartFile(path, tank.system);
        tank.water.updateCellLinkedList();
    }
    catch (const InputError &)
    {
    }
    return 0;
}
