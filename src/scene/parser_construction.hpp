#pragma once

// Building description objects from what the grammar read: POV-Ray's rules for textures
// and transforms, kept apart from the grammar so they can be tested on their own.

#include <array>
#include <optional>

#include "scene/value.hpp"

namespace solidray {

// The object's texture, created from the default texture (black pigment, default finish)
// when it has none yet: a pigment or finish written directly on an object modifies it.
Texture& texture_of(ObjectDesc& object);

// The default texture: POV-Ray's (black pigment, default finish) until `#default { … }`
// changes it for the rest of the parse. Per thread; the parser resets it when it starts.
const Texture& default_texture();
void set_default_texture(const Texture& texture);

// A transform written in an object (or a declared object being reused): moves the shape, and
// the texture already attached to it — a texture attached later is not moved.
void transform_object(ObjectDesc& object, const Transform& t);
void transform_light(LightDesc& light, const Transform& t);
void transform_scene_object(SceneObject& object, const Transform& t);
void transform_texture(Texture& texture, const Transform& t);
void transform_pigment(Pigment& pigment, const Transform& t);

// `scale v` with zero components replaced by 1 (POV-Ray's rule); `fixed` tells whether any was.
Vec3 nonzero_scale(const Vec3& s, bool& fixed);

// `matrix <12 numbers>`; nullopt when its linear part is singular.
std::optional<Transform> povray_matrix(const std::array<double, 12>& v);

// POV-Ray's default checker: blue where ⌊x⌋+⌊y⌋+⌊z⌋ is even, green where odd.
void make_checker(Pigment& pigment);
// The value pattern a keyword names (gradient, bozo, …), or nullopt (parser_pigments.cpp).
std::optional<PatternKind> value_pattern(std::string_view w);
// The list pattern a keyword names (checker, hexagon, brick, square, triangular), or nullopt.
std::optional<PatternKind> list_pattern(std::string_view w);

}  // namespace solidray
