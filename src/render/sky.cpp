#include "render/sky.hpp"

namespace solidray {

Color sky_colour(const Scene& scene, const Vec3& direction) {
  if (scene.sky.empty()) return scene.background.rgb;
  const double len = length(direction);
  if (!(len > 0)) return scene.background.rgb;
  // POV-Ray maps the direction through the sky's inverse transformation as a point, so a
  // translated sky_sphere moves its pattern; Pigment::at does exactly that.
  const Vec3 on_sphere = direction / len;
  Color result(0.0);
  Color passed(1.0);  // the share of light the layers above let through
  for (auto layer = scene.sky.rbegin(); layer != scene.sky.rend(); ++layer) {
    const ColorFT c = layer->at(on_sphere);
    result += c.rgb * (1.0 - c.filter - c.transmit) * passed;
    passed *= c.rgb * c.filter + Color(c.transmit);
    if (max_component(passed) <= 0) return result;
  }
  return result + scene.background.rgb * passed;
}

Color sky_colour_with_share(const Scene& scene, const Vec3& direction, double& clear) {
  Color result(0.0);
  Color passed(1.0);
  clear = 1.0;
  auto add_layer = [&](const ColorFT& c) {
    result += c.rgb * (1.0 - c.filter - c.transmit) * passed;
    const Color through = c.rgb * c.filter + Color(c.transmit);
    passed *= through;
    clear *= greyscale(through);
  };
  const double len = length(direction);
  if (!scene.sky.empty() && len > 0) {
    const Vec3 on_sphere = direction / len;
    for (auto layer = scene.sky.rbegin(); layer != scene.sky.rend(); ++layer) add_layer(layer->at(on_sphere));
  }
  add_layer(scene.background);
  return result;
}

}  // namespace solidray
