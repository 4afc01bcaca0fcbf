// Khronos hello_xr (libopenxr-utils) against the simulated runtime on whatever Vulkan device
// there is (lavapipe on CI): it renders, exits 0 through a runtime-driven STOPPING, and the frame
// the runtime captured shows its cubes. Also with the OpenXR core validation layer, and with the
// Vulkan validation layer that hello_xr turns on itself, neither reporting a problem.
#include <gtest/gtest.h>
#include <png.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct ClientRun {
  int exit_code = -1;
  std::string log;  // stdout and stderr together
};

// A hello_xr process: its stdin a pipe this process holds open until it exits (hello_xr quits on
// the first key, or at once on end of file), stdout and stderr to a log file.
struct Child {
  pid_t pid = -1;
  int stdin_write = -1;
  fs::path log_path;
};

Child start_hello_xr(const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                     const fs::path& log_path) {
  Child started;
  started.log_path = log_path;
  int stdin_pipe[2];
  if (pipe(stdin_pipe) != 0) return started;
  started.pid = fork();
  if (started.pid == 0) {
    dup2(stdin_pipe[0], STDIN_FILENO);
    close(stdin_pipe[0]);
    close(stdin_pipe[1]);
    FILE* log = std::fopen(log_path.c_str(), "w");
    if (log == nullptr) _exit(126);
    dup2(fileno(log), STDOUT_FILENO);
    dup2(fileno(log), STDERR_FILENO);
    for (const auto& [key, value] : env) setenv(key.c_str(), value.c_str(), 1);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);  // hello_xr is not installed
  }
  close(stdin_pipe[0]);
  started.stdin_write = stdin_pipe[1];
  return started;
}

// Waits for the process to exit, then closes its stdin and reads its log.
ClientRun finish(const Child& child) {
  ClientRun run;
  int status = 0;
  if (child.pid > 0 && waitpid(child.pid, &status, 0) == child.pid && WIFEXITED(status))
    run.exit_code = WEXITSTATUS(status);
  if (child.stdin_write >= 0) close(child.stdin_write);
  std::ifstream in(child.log_path);
  std::stringstream text;
  text << in.rdbuf();
  run.log = text.str();
  return run;
}

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;
};

Image read_png(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Image out;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) return out;
  image.format = PNG_FORMAT_RGBA;
  out.width = image.width;
  out.height = image.height;
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr) == 0) out.rgba.clear();
  return out;
}

// What one eye (half of the side-by-side capture) shows, against its most common colour.
struct EyeContent {
  double foreground_fraction = 0.0;  // pixels far from the background colour
  size_t foreground_colours = 0;     // distinct colours among them
  uint32_t foreground_checksum = 0;  // where they are, to tell the eyes apart
};

EyeContent analyse_eye(const Image& image, uint32_t x0, uint32_t width) {
  std::map<uint32_t, size_t> counts;
  const auto colour = [&](uint32_t x, uint32_t y) {
    const uint8_t* p = &image.rgba[(size_t{y} * image.width + x) * 4];
    return uint32_t{p[0]} << 16 | uint32_t{p[1]} << 8 | p[2];
  };
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = x0; x < x0 + width; ++x) counts[colour(x, y)] += 1;
  uint32_t background = 0;
  size_t most = 0;
  for (const auto& [c, n] : counts)
    if (n > most) most = n, background = c;
  const auto far = [&](uint32_t c) {
    for (int shift : {16, 8, 0})
      if (std::abs(int((c >> shift) & 0xff) - int((background >> shift) & 0xff)) > 40) return true;
    return false;
  };
  EyeContent eye;
  size_t foreground = 0;
  std::map<uint32_t, size_t> foreground_colours;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = x0; x < x0 + width; ++x)
      if (far(colour(x, y))) {
        foreground += 1;
        foreground_colours[colour(x, y)] += 1;
        eye.foreground_checksum = eye.foreground_checksum * 31 + (x - x0) * 7919 + y;
      }
  eye.foreground_fraction = double(foreground) / (double(width) * image.height);
  eye.foreground_colours = foreground_colours.size();
  return eye;
}

struct HelloXr : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "simxr_hello_xr_XXXXXX").string();
    dir = mkdtemp(pattern.data());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir);  // kept on failure, to look at
  }
  // hello_xr with frames captured into dir/<name>/frames and its log at dir/<name>.log.
  Child start(const std::string& graphics, std::map<std::string, std::string> env = {},
              const std::string& name = "hello_xr") {
    fs::create_directories(dir / name / "frames");
    env["XR_RUNTIME_JSON"] = MESEN_SIMXR_MANIFEST;
    env["MESEN_SIMXR_EXIT_AFTER_FRAMES"] = "100";
    env["MESEN_SIMXR_CAPTURE_DIR"] = (dir / name / "frames").string();
    return start_hello_xr({"hello_xr", "-g", graphics}, env, dir / (name + ".log"));
  }
  ClientRun run(const std::string& graphics, std::map<std::string, std::string> env = {}) {
    return finish(start(graphics, std::move(env)));
  }
  // The capture at frame 90 (one a second at 90 Hz) shows cubes in both eyes, seen from two
  // places (the eyes differ).
  void expect_cubes(const std::string& name = "hello_xr") {
    const fs::path frame = dir / name / "frames" / "frame_000090.png";
    ASSERT_TRUE(fs::exists(frame)) << frame;
    const Image image = read_png(frame);
    ASSERT_EQ(image.width, 2u * 1512u);
    ASSERT_EQ(image.height, 1680u);
    ASSERT_FALSE(image.rgba.empty());
    const EyeContent left = analyse_eye(image, 0, 1512);
    const EyeContent right = analyse_eye(image, 1512, 1512);
    for (const EyeContent& eye : {left, right}) {
      EXPECT_GT(eye.foreground_fraction, 0.002);  // the cubes cover a few thousand pixels
      EXPECT_LT(eye.foreground_fraction, 0.5);    // against a cleared background
      EXPECT_GE(eye.foreground_colours, 3u);      // cube faces are coloured by direction
    }
    EXPECT_NE(left.foreground_checksum, right.foreground_checksum);
  }
};

void expect_ran_to_exit(const ClientRun& run) {
  EXPECT_EQ(run.exit_code, 0) << run.log;
  EXPECT_NE(run.log.find("XR_SESSION_STATE_FOCUSED"), std::string::npos);
  EXPECT_NE(run.log.find("XR_SESSION_STATE_STOPPING->XR_SESSION_STATE_IDLE"), std::string::npos);
  EXPECT_NE(run.log.find("XR_SESSION_STATE_IDLE->XR_SESSION_STATE_EXITING"), std::string::npos);
}

// hello_xr's Vulkan debug-report lines start with the severity; "ERROR:" and "WARNING:" would be
// problems (on this runtime's calls or the app's).
void expect_no_vulkan_problems(const ClientRun& run) {
  EXPECT_NE(run.log.find("Inserted device layer \"VK_LAYER_KHRONOS_validation\""), std::string::npos)
      << "hello_xr did not turn the Vulkan validation layer on";
  EXPECT_EQ(run.log.find("ERROR:"), std::string::npos) << run.log;
  EXPECT_EQ(run.log.find("WARNING:"), std::string::npos) << run.log;
}

TEST_F(HelloXr, Vulkan2RendersCubesAndExitsThroughStopping) {
  const ClientRun result = run("Vulkan2");
  expect_ran_to_exit(result);
  expect_no_vulkan_problems(result);
  expect_cubes();
}

TEST_F(HelloXr, VulkanLegacyRendersCubesToo) {
  const ClientRun result = run("Vulkan");
  expect_ran_to_exit(result);
  expect_no_vulkan_problems(result);
  expect_cubes();
}

TEST_F(HelloXr, CoreValidationLayerFindsNothingWrong) {
  const ClientRun result = run("Vulkan2", {{"XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation"}});
  expect_ran_to_exit(result);
  EXPECT_NE(result.log.find("Core Validation output type"), std::string::npos) << "the layer did not load";
  EXPECT_EQ(result.log.find("VUID-"), std::string::npos) << result.log;
  EXPECT_EQ(result.log.find("Error"), std::string::npos) << result.log;
  expect_cubes();
}

// Two processes with two scenarios are two people: each loads its own runtime, plays its own
// seat, and runs to its own end at the same time as the other.
TEST_F(HelloXr, TwoProcessesWithTwoScenariosAreTwoPeople) {
  const std::string scenarios = MESEN_SOURCE_DIR "/assets/simxr/";
  Child a = start("Vulkan2", {{"MESEN_SIMXR_SCENARIO", scenarios + "seat_a.toml"}}, "seat_a");
  Child b = start("Vulkan2", {{"MESEN_SIMXR_SCENARIO", scenarios + "seat_b.toml"}}, "seat_b");
  const ClientRun run_a = finish(a);
  const ClientRun run_b = finish(b);
  expect_ran_to_exit(run_a);
  expect_ran_to_exit(run_b);
  expect_cubes("seat_a");
  expect_cubes("seat_b");
}

}  // namespace
