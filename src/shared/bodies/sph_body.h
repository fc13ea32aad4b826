// A body: a name in its system, an optional shape seen through its level set, a material, the
// particles that fill it, the kernel they interact with (h = 1.05 dx unless the case says
// otherwise) and the cell-linked list over the system's domain that relations find neighbours in.
// FluidBody, SolidBody and ObserverBody say what part a body plays.
#pragma once

#include "base_particles.h"
#include "cell_linked_list.h"
#include "verlet_list.h"
#include "level_set_shape.h"
#include "material.h"
#include "sph_system.h"
#include "wendland_c2_kernel.h"

#include <memory>
#include <optional>

namespace bodyfit
{
enum class BodyRole
{
    Generic,
    Fluid,
    Solid,
    Observer
};

class SPHBody
{
  public:
    /** Throws InputError when the shape does not fit in the system's domain. A body without a
     *  shape gets its particles from elsewhere (a reload file, a lattice in a box, observer points). */
    SPHBody(SPHSystem &system, const std::string &name, std::shared_ptr<const LevelSetShape> shape = nullptr,
            Real h_ratio = WendlandC2Kernel::default_h_ratio);
    virtual ~SPHBody();
    SPHBody(const SPHBody &) = delete;
    SPHBody &operator=(const SPHBody &) = delete;

    const std::string &name() const { return name_; }
    SPHSystem &system() { return system_; }
    const SPHSystem &system() const { return system_; }
    BodyRole role() const { return role_; }
    bool hasShape() const { return shape_ != nullptr; }
    /** Throws InputError for a body without a shape. */
    const LevelSetShape &shape() const;
    /** The shape as shared, so that another body can be made of the same shape; null if none. */
    std::shared_ptr<const LevelSetShape> sharedShape() const { return shape_; }
    /** h / dx, as the body was made with. */
    Real smoothingRatio() const { return h_ratio_; }
    Real dx() const { return system_.referenceSpacing(); }
    const WendlandC2Kernel &kernel() const { return kernel_; }
    BaseParticles &particles() { return particles_; }
    const BaseParticles &particles() const { return particles_; }

    void setMaterial(std::shared_ptr<const Material> material) { material_ = std::move(material); }
    bool hasMaterial() const { return material_ != nullptr; }
    /** The material as shared, so that another body can be of the same one; null if none. */
    std::shared_ptr<const Material> sharedMaterial() const { return material_; }
    /** The material as the kind a dynamics class needs; InputError naming the body otherwise. */
    template <class MaterialType>
    const MaterialType &material() const
    {
        const auto *material = dynamic_cast<const MaterialType *>(material_.get());
        if (!material)
            throw InputError("body '" + name_ + "' needs a material of kind " + MaterialType::kind +
                             (material_ ? ", but has '" + material_->name() + "'" : ", but has none"));
        return *material;
    }

    /** The skin of the cell-linked list (see CellLinkedList): 0 (the default) when the list is
     *  rebuilt whenever the particles move. */
    void setNeighbourSkin(Real skin);
    /** Keeps a list of the body's own pairs within the cut-off plus the neighbour skin (a Verlet
     *  list), rebuilt by updateNeighbourLists; inner relations then loop over it instead of the
     *  cells: half the candidates, all of them in one contiguous run per particle. */
    void keepPairList();
    /** The body's own pairs if it keeps them (keepPairList), else null. */
    const VerletList *pairList() const { return pair_list_ ? &*pair_list_ : nullptr; }
    /** True when the inner neighbours must be rebuilt before the next loop: always without a skin,
     *  else once some particle moved farther than the skin allows (the pair list's half skin, the
     *  cell list's whole skin). */
    bool neighboursNeedRebuild() const;
    /** How much farther the particles may move (the farthest first) before a pair within the
     *  cut-off could be missed: the allowance neighboursNeedRebuild tests. */
    Real neighbourMoveAllowance() const;
    CellLinkedList &cellLinkedList() { return cell_list_; }
    const CellLinkedList &cellLinkedList() const { return cell_list_; }
    /** Removes the particles that have left the system's domain (counted in particlesLost()),
     *  then bins the rest; the pair list, if kept, is rebuilt only when indices changed (it has
     *  its own criterion for motion). Enough for probes that read the cells. */
    void updateCellLinkedList();
    /** The cell list and the pair list, if kept: what relations call after the particles moved. */
    void updateNeighbourLists();
    /** Particles removed because they left the domain, since the body was made. */
    std::size_t particlesLost() const { return particles_lost_; }
    /** Reorders every particle variable into cell order, so that particles close in space are
     *  close in memory, and rebuilds the list. Indices change; the configuration does not. */
    void sortParticlesByCell();

  protected:
    void setRole(BodyRole role) { role_ = role; }

  private:
    SPHSystem &system_;
    std::string name_;
    BodyRole role_ = BodyRole::Generic;
    std::shared_ptr<const LevelSetShape> shape_;
    Real h_ratio_;
    std::shared_ptr<const Material> material_;
    WendlandC2Kernel kernel_;
    BaseParticles particles_;
    CellLinkedList cell_list_;
    std::optional<VerletList> pair_list_;
    std::size_t particles_lost_ = 0;
};

/** A body of fluid: its particles move with the flow and may leave the domain. */
class FluidBody : public SPHBody
{
  public:
    template <typename... Args>
    explicit FluidBody(Args &&...args) : SPHBody(std::forward<Args>(args)...) { setRole(BodyRole::Fluid); }
};

/** A solid body: walls, or a rigid body moved as a whole. */
class SolidBody : public SPHBody
{
  public:
    template <typename... Args>
    explicit SolidBody(Args &&...args) : SPHBody(std::forward<Args>(args)...) { setRole(BodyRole::Solid); }
};

/** Points that measure the other bodies (probes); they take part in no dynamics of their own. */
class ObserverBody : public SPHBody
{
  public:
    template <typename... Args>
    explicit ObserverBody(Args &&...args) : SPHBody(std::forward<Args>(args)...) { setRole(BodyRole::Observer); }
};
} // namespace bodyfit
