// The view block every pipeline reads (mirrored by src/render/view_slots.hpp): one per render
// pass, bound with a dynamic offset; with multiview (a stereo target) gl_ViewIndex picks the eye,
// and without it gl_ViewIndex is 0 (GL_EXT_multiview; Vulkan spec "ViewIndex"). The including
// shader defines VIEWS_BINDING (its set 0 binding) and enables GL_EXT_multiview.

layout(set = 0, binding = VIEWS_BINDING) uniform Views {
  mat4 clip_from_world[2];        // per view: Vulkan clip space from the world
  vec4 camera_position_world[2];  // per view: xyz, the eye in the world
  vec4 viewport_px;               // xy: the target's size in pixels (every view the same)
} views;
