#include "scene/value.hpp"

namespace solidray {

ColorFT Numeric::as_color() const {
  switch (kind) {
    case Kind::scalar:
      // POV-Ray: a lone float used as a colour sets all five components (`color 0.5`).
      return ColorFT{Color(c[0]), c[0], c[0]};
    case Kind::vector:
      return ColorFT{Color(c[0], c[1], size > 2 ? c[2] : 0.0), size > 3 ? c[3] : 0.0, size > 4 ? c[4] : 0.0};
    case Kind::color:
      break;
  }
  return ColorFT{Color(c[0], c[1], c[2]), c[3], c[4]};
}

std::string_view type_name(const Value& v) {
  struct Namer {
    std::string_view operator()(const Numeric& n) const {
      switch (n.kind) {
        case Numeric::Kind::scalar:
          return "float";
        case Numeric::Kind::vector:
          return "vector";
        case Numeric::Kind::color:
          return "colour";
      }
      return "number";
    }
    std::string_view operator()(const std::string&) const { return "string"; }
    std::string_view operator()(const Shared<SceneObject>& o) const {
      return std::holds_alternative<LightDesc>(*o) ? "light_source" : "object";
    }
    std::string_view operator()(const Shared<Pigment>&) const { return "pigment"; }
    std::string_view operator()(const Shared<Finish>&) const { return "finish"; }
    std::string_view operator()(const Shared<Texture>&) const { return "texture"; }
    std::string_view operator()(const Shared<Transform>&) const { return "transform"; }
    std::string_view operator()(const Shared<CameraDesc>&) const { return "camera"; }
    std::string_view operator()(const Shared<MacroDef>&) const { return "macro"; }
    std::string_view operator()(const Shared<FunctionDef>&) const { return "function"; }
    std::string_view operator()(const Shared<Spline>&) const { return "spline"; }
    std::string_view operator()(const UnsupportedValue&) const { return "placeholder for an unsupported feature"; }
    std::string_view operator()(const ArrayRef&) const { return "array"; }
    std::string_view operator()(const Shared<Interior>&) const { return "interior"; }
    std::string_view operator()(const Shared<Material>&) const { return "material"; }
    std::string_view operator()(const Shared<ColorMap>&) const { return "color_map"; }
    std::string_view operator()(const Shared<PigmentMap>&) const { return "pigment_map"; }
    std::string_view operator()(const Shared<Normal>&) const { return "normal"; }
    std::string_view operator()(const Shared<SkySphereDesc>&) const { return "sky_sphere"; }
    std::string_view operator()(const Shared<FogDesc>&) const { return "fog"; }
    std::string_view operator()(const Shared<Media>&) const { return "media"; }
    std::string_view operator()(const Shared<RainbowDesc>&) const { return "rainbow"; }
  };
  return std::visit(Namer{}, v);
}

}  // namespace solidray
