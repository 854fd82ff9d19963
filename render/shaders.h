// The GLSL 3.30 sources of the renderer's programs. Those that shade take "#define SHADOWS 0|1" after #version.
#pragma once

#include <string>

namespace render::shaders {

/// A link shape, transformed by u_world_from_shape and u_clip_from_world, with its shadow map coordinates.
extern const char* const kSceneVertex;
/// Blinn-Phong with a directional light, hemisphere ambient and a PCF shadow lookup: the links.
extern const char* const kSceneFragment;
/// The ground grid (at its height): checker coordinates, shadow lookup coordinates and fog per vertex.
extern const char* const kGroundVertex;
/// The ground: a filtered checker lit from above, shadowed, fading into the horizon with distance.
extern const char* const kGroundFragment;
/// Depth only, from the light.
extern const char* const kShadowVertex;
/// Writes nothing but depth.
extern const char* const kShadowFragment;
/// Label and camera depth: the vertex stage also passes z along the optical axis.
extern const char* const kLabelVertex;
/// Writes u_label (unsigned) to attachment 0 and the camera z in depth units (rounded, saturated, 0 for none)
/// to attachment 1.
extern const char* const kLabelFragment;
/// A grid over the screen at the far plane, coloured per vertex by the elevation of its view ray.
extern const char* const kSkyVertex;
/// The interpolated sky colour.
extern const char* const kSkyFragment;

/// One triangle covering the screen.
extern const char* const kResolveVertex;
/// The mean of the four samples of u_samples at each pixel: the multisample resolve.
extern const char* const kResolveFragment;
/// Resolves the multisampled shapes over the single-sampled backdrop.
extern const char* const kCompositeFragment;

/// `source` with `defines` (whole lines) inserted after its #version line.
std::string withDefines(const char* source, const std::string& defines);

}  // namespace render::shaders
