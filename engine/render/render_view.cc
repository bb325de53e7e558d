#include "engine/render/render_view.h"

namespace vtr {

std::string render_channel_names(std::uint32_t channels) {
  static const std::pair<RenderChannel, const char*> kNames[] = {
      {kRenderRange, "range"},       {kRenderCosIncidence, "cos_incidence"},
      {kRenderMaterial, "material"}, {kRenderObjectId, "object_id"},
      {kRenderColor, "color"},       {kRenderIrRadiance, "ir_radiance"},
      {kRenderNormal, "normal"},     {kRenderDepth, "depth"}};
  std::string out;
  for (const auto& [bit, name] : kNames) {
    if ((channels & bit) != 0) out += (out.empty() ? "" : ", ") + std::string(name);
  }
  return out;
}

}  // namespace vtr
