#include "common/params.h"

namespace gfx {

int64_t BusParams::priority_of(const std::string& m) const {
  if (m == "video") return priority_video;
  if (m == "cpu") return priority_cpu;
  if (m == "cmd_fetch") return priority_cmd_fetch;
  if (m == "vertex_fetch") return priority_vertex_fetch;
  if (m == "texture") return priority_texture;
  if (m == "depth") return priority_depth;
  if (m == "color") return priority_color;
  return 50;
}

int64_t BusParams::weight_of(const std::string& m) const {
  if (m == "video") return weight_video;
  if (m == "cpu") return weight_cpu;
  if (m == "cmd_fetch") return weight_cmd_fetch;
  if (m == "vertex_fetch") return weight_vertex_fetch;
  if (m == "texture") return weight_texture;
  if (m == "depth") return weight_depth;
  if (m == "color") return weight_color;
  return 1;
}

}  // namespace gfx
