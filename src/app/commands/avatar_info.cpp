// `mesen avatar-info FILE`: what mesen makes of an avatar file (format, counts, humanoid bones,
// expressions, lookAt, warnings), or the one error that stops it loading.
#include <memory>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/usage_error.hpp"
#include "commands/commands.hpp"
#include "mesen/show/studio_set.hpp"
#include "mesen/avatar/load.hpp"
#include "mesen/avatar/summary.hpp"

namespace mesen::app {
namespace {

using namespace mesen::avatar;

const char* override_name(ExpressionOverride o) {
  return o == ExpressionOverride::block ? "block" : o == ExpressionOverride::blend ? "blend" : "none";
}

std::string range(const RangeMap& m, const char* unit) {
  return fmt::format("{:g}°→{:g}{}", m.input_max_deg, m.output_scale, unit);
}

void print_info(const AvatarModel& model) {
  fmt::print("avatar '{}': {}", model.source, format_name(model.format));
  if (!model.vrm_spec_version.empty()) fmt::print(" (spec {})", model.vrm_spec_version);
  if (!model.meta.name.empty()) fmt::print(", '{}'", model.meta.name);
  if (!model.meta.authors.empty()) fmt::print(" by {}", fmt::join(model.meta.authors, ", "));
  fmt::print("\n");
  if (model.turned_to_face_plus_z) fmt::print("turned 180° about +Y to face +Z (VRM 0.x faces -Z)\n");

  const AvatarCounts c = count_contents(model);
  fmt::print("counts: {} nodes, {} meshes ({} primitives, {} vertices, {} triangles, {} morph targets), "
             "{} materials ({} MToon), {} textures, {} images ({} decoded), {} skins ({} joints, at most {} in one; "
             "up to {} influences a vertex)\n",
             c.nodes, c.meshes, c.primitives, c.vertices, c.triangles, c.morph_targets, c.materials, c.mtoon_materials,
             c.textures, c.images, c.decoded_images, c.skins, c.joints, c.max_joints_per_skin, c.max_influences);

  const Humanoid& h = model.humanoid;
  fmt::print("humanoid ({}): {} of {} bones, eyes: {}\n", source_name(h.source), h.bone_count(), kHumanoidBoneCount,
             h.has_eyes() ? "yes" : "no");
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const int node = h.node_of_bone[static_cast<std::size_t>(b)];
    if (node >= 0)
      fmt::print("  {:<24} node {} '{}'\n", bone_name(static_cast<HumanoidBone>(b)), node,
                 model.nodes[static_cast<std::size_t>(node)].name);
  }
  if (h.source != HumanoidSource::none)
    for (const HumanoidBone b : h.missing_required()) fmt::print("  {:<24} MISSING (required)\n", bone_name(b));
  if (show::looks_like_a_set(model))
    fmt::print("  NOT AN AVATAR: this is a set (it has seat nodes and no humanoid bones); give it to render --set\n");
  else if (h.bone_count() == 0)
    fmt::print("  NOT AN AVATAR: no humanoid bones (a plain glTF needs --bone-map; a VRM names its bones)\n");

  fmt::print("expressions: {}\n", model.expressions.size());
  for (const Expression& e : model.expressions)
    fmt::print("  {:<16} {}{} morph binds {}, colour binds {}, texture binds {}, overrides blink={} lookAt={} mouth={}\n",
               e.name, e.is_preset ? "preset" : "custom", e.is_binary ? " binary," : ",", e.morph_target_binds.size(),
               e.material_color_binds.size(), e.texture_transform_binds.size(), override_name(e.override_blink),
               override_name(e.override_look_at), override_name(e.override_mouth));

  if (!model.look_at) {
    fmt::print("lookAt: none (no eyes: the gaze turns the head only)\n");
  } else {
    const LookAt& la = *model.look_at;
    const char* unit = la.type == LookAtType::bone ? "°" : "";
    fmt::print("lookAt: {}, offset from head ({:.3f}, {:.3f}, {:.3f}) m; horizontal inner {}, outer {}, down {}, up {}\n",
               la.type == LookAtType::bone ? "bone" : "expression", la.offset_from_head_bone_m.x, la.offset_from_head_bone_m.y,
               la.offset_from_head_bone_m.z, range(la.horizontal_inner, unit), range(la.horizontal_outer, unit),
               range(la.vertical_down, unit), range(la.vertical_up, unit));
  }
  fmt::print("warnings: {}\n", model.warnings.size());
  for (const std::string& w : model.warnings) fmt::print("  {}\n", w);
}

}  // namespace

void add_avatar_info_command(CLI::App& app) {
  struct Options {
    std::string file;
    std::string bone_map;
    bool no_images = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("avatar-info", "What mesen reads in an avatar file (.vrm, .glb, .gltf)");
  cmd->add_option("file", o->file, "the avatar file")->required();
  cmd->add_option("--bone-map", o->bone_map, "for plain glTF: humanoid bones from this file ('bone = node name' lines)");
  cmd->add_flag("--no-images", o->no_images, "do not decode the images (faster)");
  cli::examples(cmd, {"mesen avatar-info assets/avatars/host.vrm", "mesen avatar-info model.glb --bone-map bones.txt"});
  cmd->callback([o] {
    LoadOptions options;
    options.decode_images = !o->no_images;
    if (!o->bone_map.empty()) options.humanoid_mapping = read_humanoid_mapping_file(o->bone_map);
    print_info(cli::reading_input([&] { return load_avatar(o->file, options); }));
  });
}

}  // namespace mesen::app
