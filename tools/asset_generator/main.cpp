// mesen_make_assets: writes the project's own default avatars (VRM 1.0) and studio set (glTF)
// from code, deterministically, and optionally previews of them (PNG).
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "avatar.hpp"
#include "preview.hpp"
#include "studio.hpp"

namespace {

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("could not write '" + path + "' (does the folder exist?)");
  std::printf("%s: %zu bytes\n", path.c_str(), bytes.size());
}

void print_counts(const mesen::assets::BuiltAvatar& a) {
  std::size_t vertices = 0, triangles = 0;
  for (const mesen::assets::Mesh& m : a.meshes) {
    std::size_t v = 0, t = 0;
    for (const mesen::assets::Primitive& p : m.primitives) {
      v += p.positions_m.size();
      t += p.indices.size() / 3;
    }
    std::printf("  %s/%s: %zu primitives, %zu vertices, %zu triangles, %zu morph targets\n", a.spec.id.c_str(), m.name.c_str(),
                m.primitives.size(), v, t, m.target_names.size());
    vertices += v;
    triangles += t;
  }
  std::printf("  %s: %zu vertices, %zu triangles, %zu joints\n", a.spec.id.c_str(), vertices, triangles, a.skeleton.bones.size());
}

int usage() {
  std::fprintf(stderr,
               "usage: mesen_make_assets [--assets DIR] [--previews DIR]\n"
               "  --assets DIR    write DIR/avatars/{host,guest,panelist}.vrm, DIR/set/studio.glb, studio_three.glb\n"
               "  --previews DIR  write DIR/avatars_preview.png and DIR/studio_preview.png\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string assets_dir, previews_dir;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if ((arg == "--assets" || arg == "--previews") && k + 1 < argc)
      (arg == "--assets" ? assets_dir : previews_dir) = argv[++k];
    else
      return usage();
  }
  if (assets_dir.empty() && previews_dir.empty()) return usage();
  try {
    using namespace mesen::assets;
    std::vector<BuiltAvatar> avatars = {build_avatar(host_spec()), build_avatar(guest_spec()),
                                        build_avatar(panelist_spec())};
    const StudioSet studio = make_studio(2);
    if (!assets_dir.empty()) {
      for (const BuiltAvatar& a : avatars) {
        write_file(assets_dir + "/avatars/" + a.spec.id + ".vrm", avatar_vrm_bytes(a));
        print_counts(a);
      }
      write_file(assets_dir + "/set/studio.glb", studio_glb_bytes(studio));
      write_file(assets_dir + "/set/studio_three.glb", studio_glb_bytes(make_studio(3)));
    }
    if (!previews_dir.empty()) {
      write_avatars_preview(avatars, previews_dir + "/avatars_preview.png");
      write_studio_preview(studio, previews_dir + "/studio_preview.png");
      std::printf("%s/avatars_preview.png, %s/studio_preview.png\n", previews_dir.c_str(), previews_dir.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mesen_make_assets: %s\n", e.what());
    return 1;
  }
  return 0;
}
