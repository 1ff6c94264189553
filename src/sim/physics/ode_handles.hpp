#pragma once
// Move-only owners of the ODE handles the simulator creates (internal): a world, a space, a joint group,
// heightfield and trimesh data. Each destroys its handle once, when it goes out of scope.

#include <ode/ode.h>

#include <mutex>
#include <utility>

namespace mobmanip::sim::physics {

/// Initialises ODE once per process (every ODE world of the simulator is made after it).
inline void ode_init_once() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
  });
}

/// \brief Owns one ODE handle `Id` and destroys it with `Destroy` (null: nothing to destroy).
/// Invariant: at most one OdeHandle holds a given handle.
template <class Id, void (*Destroy)(Id)>
class OdeHandle {
 public:
  OdeHandle() = default;
  explicit OdeHandle(Id id) : id_(id) {}
  ~OdeHandle() { reset(); }
  OdeHandle(const OdeHandle&) = delete;
  OdeHandle& operator=(const OdeHandle&) = delete;
  OdeHandle(OdeHandle&& other) noexcept : id_(std::exchange(other.id_, nullptr)) {}
  OdeHandle& operator=(OdeHandle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, nullptr);
    }
    return *this;
  }

  Id get() const { return id_; }
  explicit operator bool() const { return id_ != nullptr; }
  /// Destroys the handle held (if any) and holds `id` instead.
  void reset(Id id = nullptr) {
    if (id_) Destroy(id_);
    id_ = id;
  }

 private:
  Id id_ = nullptr;
};

/// A world: destroying it destroys its bodies and joints.
using WorldHandle = OdeHandle<dWorldID, dWorldDestroy>;
/// A space: destroying it destroys the geoms in it (cleanup mode 1, ODE's default).
using SpaceHandle = OdeHandle<dSpaceID, dSpaceDestroy>;
/// A joint group (the contact joints of one step).
using JointGroupHandle = OdeHandle<dJointGroupID, dJointGroupDestroy>;
/// Heightfield data: must outlive the geoms built on it.
using HeightfieldDataHandle = OdeHandle<dHeightfieldDataID, dGeomHeightfieldDataDestroy>;
/// Trimesh data: must outlive the geoms built on it.
using TriMeshDataHandle = OdeHandle<dTriMeshDataID, dGeomTriMeshDataDestroy>;

}  // namespace mobmanip::sim::physics
