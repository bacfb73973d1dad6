#include "raster_engine.h"

#include <stdexcept>

namespace gfx {

RasterAlgorithm raster_algorithm_from_name(const std::string& name) {
  if (name == "tiled") return RasterAlgorithm::Tiled;
  throw std::invalid_argument("unknown raster algorithm " + name);
}

const char* raster_algorithm_name(RasterAlgorithm a) {
  switch (a) {
    case RasterAlgorithm::Tiled: return "tiled";
  }
  return "?";
}

}  // namespace gfx
