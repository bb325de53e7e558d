// Mirrors the visible bodies of a World into a RangeRenderer and keeps their poses current.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/render/range_renderer.h"
#include "engine/world.h"

namespace vtr {

/// The renderer's view of a world. Object ids are body index + 1; material indices follow
/// `material_names` (the scenario's materials in sorted order).
class WorldRenderScene {
 public:
  /// Uploads every body's visual mesh once (bodies sharing a mesh share the upload).
  WorldRenderScene(const World& world, const std::vector<std::string>& material_names,
                   RangeRenderer& renderer);

  /// Copies the current pose of every moving body into the renderer. Cheap to call once a step.
  void sync(const World& world);

  /// Renderer object id of a body index (body index + 1).
  static std::uint32_t object_id_of_body(std::size_t body_index) {
    return static_cast<std::uint32_t>(body_index + 1);
  }

 private:
  struct Placed {
    std::size_t body;
    std::size_t object;
  };
  RangeRenderer& renderer_;
  std::vector<Placed> moving_;
  std::int64_t synced_step_ = -1;
};

}  // namespace vtr
