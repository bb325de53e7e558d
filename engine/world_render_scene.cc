#include "engine/world_render_scene.h"

#include <algorithm>

namespace vtr {

WorldRenderScene::WorldRenderScene(const World& world,
                                   const std::vector<std::string>& material_names,
                                   RangeRenderer& renderer)
    : renderer_(renderer) {
  std::map<const TriangleMesh*, std::size_t> uploaded;
  for (std::size_t i = 0; i < world.body_count(); ++i) {
    const auto& visual = world.body_visual(i);
    if (!visual) continue;
    auto it = uploaded.find(visual.get());
    if (it == uploaded.end())
      it = uploaded.emplace(visual.get(), renderer_.add_mesh(*visual)).first;
    const auto material =
        std::find(material_names.begin(), material_names.end(), world.body_material(i));
    const auto material_index = static_cast<std::uint16_t>(material - material_names.begin());
    const std::size_t object =
        renderer_.add_object(it->second, object_id_of_body(i), material_index);
    renderer_.set_object_pose(object, world.state(i).pose());
    if (world.body_kind(i) != BodyKind::kStatic) moving_.push_back({i, object});
  }
}

void WorldRenderScene::sync(const World& world) {
  if (world.step_index() == synced_step_) return;
  synced_step_ = world.step_index();
  for (const Placed& p : moving_) renderer_.set_object_pose(p.object, world.state(p.body).pose());
}

}  // namespace vtr
