// The operator console under Xvfb on lavapipe (label e2e): `mesen studio --console` on a display
// of its own, a screenshot taken through X shows the program (the set and both avatars) and eight
// previews that differ from one another; Up held flies the free camera; the keys 4 and Space, pressed through XTEST, cut the
// close-up of seat a to program, and the program then shows what that preview showed; a click on
// seat a's alpha slider changes its alpha in the studio; R stops the recording and R again starts
// a second file.
#include <gtest/gtest.h>

#include "mesen/render/png_file.hpp"
#include "mp4_probe.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mesen/render/png_file.hpp"

extern char** environ;

namespace {

constexpr int kWidth = 1280, kHeight = 800;
// The console's layout for 1280×800 (src/ui/console_panels.hpp, Layout): the program at (8, 8),
// 828×465; eight previews (the last the free camera) of 151×84 from (8, 481), 8 px apart.
constexpr int kGap = 8, kProgramW = 828, kProgramH = 465, kPreviewsY = 481, kPreviewW = 151, kPreviewH = 84, kPreviews = 8;

using Clock = std::chrono::steady_clock;

pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& env_extra, const std::string& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
  for (const std::string& e : env_extra) env_strings.push_back(e);
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  const int r = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&files);
  return r == 0 ? pid : -1;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Polls until `done` or the time runs out (the console draws a frame every 0.2 s on lavapipe).
template <typename F>
bool wait_for(F done, double seconds) {
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling, not waiting for a guess
  }
  return done();
}

struct Screen {
  std::vector<std::array<uint8_t, 3>> rgb;  // kWidth × kHeight
  const std::array<uint8_t, 3>& at(int x, int y) const { return rgb[size_t(y) * kWidth + size_t(x)]; }
};

Screen screenshot(Display* display) {
  XImage* image = XGetImage(display, DefaultRootWindow(display), 0, 0, kWidth, kHeight, AllPlanes, ZPixmap);
  Screen s;
  s.rgb.resize(size_t(kWidth) * kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const unsigned long p = XGetPixel(image, x, y);
      s.rgb[size_t(y) * kWidth + size_t(x)] = {uint8_t((p >> 16) & 0xff), uint8_t((p >> 8) & 0xff), uint8_t(p & 0xff)};
    }
  XDestroyImage(image);
  return s;
}

// A region averaged down to 16 × 9 cells (so pictures of different sizes compare).
std::vector<double> cells(const Screen& s, int x0, int y0, int w, int h) {
  std::vector<double> out(16 * 9 * 3, 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t cell = size_t(y * 9 / h) * 16 + size_t(x * 16 / w);
      for (int c = 0; c < 3; ++c) out[cell * 3 + size_t(c)] += s.at(x0 + x, y0 + y)[size_t(c)];
    }
  const double per_cell = double(w) * h / (16.0 * 9.0);
  for (double& v : out) v /= per_cell;
  return out;
}
double difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d / double(a.size());
}
std::vector<double> program_cells(const Screen& s) { return cells(s, kGap, kGap, kProgramW, kProgramH); }
std::vector<double> preview_cells(const Screen& s, int i) {
  return cells(s, kGap + i * (kPreviewW + kGap), kPreviewsY, kPreviewW, kPreviewH);
}

// The preview the program looks most like, and by how much it differs from it.
int nearest_preview(const Screen& s, double& by) {
  const std::vector<double> program = program_cells(s);
  int nearest = -1;
  by = 1e9;
  for (int i = 0; i < kPreviews; ++i) {
    const double d = difference(program, preview_cells(s, i));
    if (d < by) {
      by = d;
      nearest = i;
    }
  }
  return nearest;
}

// The guest's yellow hoodie and the host's navy suit (as the demo's tests find them).
double share(const Screen& s, int x0, int y0, int w, int h, bool (*is_it)(const std::array<uint8_t, 3>&)) {
  int n = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) n += is_it(s.at(x, y)) ? 1 : 0;
  return double(n) / (double(w) * h);
}
bool hoodie(const std::array<uint8_t, 3>& p) { return p[0] > 180 && p[1] > 100 && p[1] < 200 && p[2] < 90 && p[0] - p[1] > 30; }
bool suit(const std::array<uint8_t, 3>& p) { return p[0] < 64 && p[1] >= 32 && p[1] < 72 && p[2] >= 80 && p[2] < 130; }

void press(Display* display, KeySym key) {
  const KeyCode code = XKeysymToKeycode(display, key);
  XTestFakeKeyEvent(display, code, True, 0);
  XTestFakeKeyEvent(display, code, False, 0);
  XFlush(display);
}

// Xvfb on a display it picks itself (-displayfd), and a connection to it.
struct XServer {
  pid_t pid = -1;
  Display* display = nullptr;
  std::string name;
  std::filesystem::path dir;
};

XServer start_x(const std::string& what) {
  XServer x;
  x.dir = std::filesystem::temp_directory_path() / ("mesen_" + what + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(x.dir);
  int number_pipe[2];
  if (pipe(number_pipe) != 0) return x;
  x.pid = spawn({XVFB, "-displayfd", std::to_string(number_pipe[1]), "-screen", "0", "1280x800x24", "-nolisten", "tcp"}, {},
                (x.dir / "xvfb.log").string());
  close(number_pipe[1]);
  std::string number;
  pollfd readable{number_pipe[0], POLLIN, 0};
  while (number.find('\n') == std::string::npos && poll(&readable, 1, 15000) > 0) {
    char c[16];
    const ssize_t n = read(number_pipe[0], c, sizeof c);
    if (n <= 0) break;
    number.append(c, size_t(n));
  }
  close(number_pipe[0]);
  if (number.find('\n') == std::string::npos) return x;
  x.name = ":" + number.substr(0, number.find('\n'));
  wait_for([&] { return (x.display = XOpenDisplay(x.name.c_str())) != nullptr; }, 15.0);
  return x;
}

void stop(XServer& x, pid_t child) {
  int status = 0;
  if (child > 0) {
    kill(child, SIGTERM);
    waitpid(child, &status, 0);
  }
  if (x.display) XCloseDisplay(x.display);
  x.display = nullptr;
  if (x.pid > 0) {
    kill(x.pid, SIGTERM);
    waitpid(x.pid, &status, 0);
  }
}

TEST(Console, ShowsTheProgramAndPreviewsAndTheKeysCutAndDissolve) {
  XServer x = start_x("console");
  ASSERT_NE(x.display, nullptr) << "Xvfb did not start: " << read_file((x.dir / "xvfb.log").string());
  Display* display = x.display;
  const std::filesystem::path& dir = x.dir;
  const std::string& display_name = x.name;
  const std::string log = (dir / "studio.log").string();
  const std::string take_1 = (dir / "show.mp4").string(), take_2 = (dir / "show-2.mp4").string();
  const pid_t studio = spawn({MESEN_EXE, "studio", "--listen", "127.0.0.1:0", "--seconds", "120", "--console", "--rate", "30",
                              "--record", take_1},
                             {"DISPLAY=" + display_name}, log);
  ASSERT_GT(studio, 0);
  const auto cleanup = [&] { stop(x, studio); };
  if (!wait_for([&] { return read_file(log).find("console: showing the program") != std::string::npos; }, 60.0)) {
    cleanup();
    FAIL() << "the console never showed a frame: " << read_file(log);
  }
  // The first frames have the program and every preview drawn once they have all come back.
  Screen before;
  wait_for([&] {
    before = screenshot(display);
    return share(before, kGap, kGap, kProgramW, kProgramH, hoodie) > 0.005;
  }, 20.0);

  // The program (the director's first shot, the two-shot) shows both performers.
  const double guest = share(before, kGap, kGap, kProgramW, kProgramH, hoodie), host = share(before, kGap, kGap, kProgramW, kProgramH, suit);
  std::printf("program: the guest's hoodie on %.1f%%, the host's suit on %.1f%% of it\n", 100 * guest, 100 * host);
  EXPECT_GT(guest, 0.005);
  EXPECT_GT(host, 0.005);
  // Eight previews, each unlike the others.
  double least = 1e9;
  for (int i = 0; i < kPreviews; ++i)
    for (int j = i + 1; j < kPreviews; ++j) least = std::min(least, difference(preview_cells(before, i), preview_cells(before, j)));
  std::printf("the two most alike previews differ by %.1f (of 255) on average\n", least);
  EXPECT_GT(least, 3.0);

  // Up held: the free camera (the eighth preview) flies forward; the wide one stays put.
  const KeyCode up = XKeysymToKeycode(display, XK_Up);
  XTestFakeMotionEvent(display, -1, 400, 300, 0);
  XTestFakeKeyEvent(display, up, True, 0);
  XFlush(display);
  Screen flown;
  const bool flew = wait_for([&] {
    flown = screenshot(display);
    return difference(preview_cells(flown, 7), preview_cells(before, 7)) > 8.0;
  }, 20.0);
  XTestFakeKeyEvent(display, up, False, 0);
  XFlush(display);
  const double free_moved = difference(preview_cells(flown, 7), preview_cells(before, 7));
  const double wide_moved = difference(preview_cells(flown, 0), preview_cells(before, 0));
  std::printf("Up held: the free camera's preview changed by %.1f, the wide one's by %.1f\n", free_moved, wide_moved);
  EXPECT_TRUE(flew);
  EXPECT_LT(wide_moved, 2.0);

  // 4 previews closeup-a, Space cuts it: the program turns into what that preview shows.
  XTestFakeMotionEvent(display, -1, 400, 300, 0);
  press(display, XK_4);
  press(display, XK_space);
  const bool said = wait_for([&] { return read_file(log).find("cut to closeup-a (the operator's") != std::string::npos; }, 20.0);
  Screen after;
  // The director may have cut on its own meanwhile: wait for the frame that shows the operator's
  // cut, the program most like the fourth preview (a frame every 0.2 s), 20 s at most.
  int nearest = -1;
  double nearest_difference = 1e9;
  const bool changed = wait_for([&] {
    after = screenshot(display);
    nearest = nearest_preview(after, nearest_difference);
    return nearest == 3 && difference(program_cells(after), program_cells(before)) > 10.0;
  }, 20.0);
  // 1 previews the wide shot, Enter dissolves to it over a second: the program ends as the wide.
  press(display, XK_1);
  press(display, XK_Return);
  const bool dissolving =
      wait_for([&] { return read_file(log).find("dissolve to wide over 1 s (the operator's") != std::string::npos; }, 20.0);
  int dissolved_to = -1;
  double dissolved_difference = 1e9;
  const bool dissolved = wait_for([&] {
    dissolved_to = nearest_preview(screenshot(display), dissolved_difference);
    return dissolved_to == 0;
  }, 20.0);
  // A click a fifth of the way along seat a's alpha slider (x 16 … 424 for 0 … 1.5, at y 682)
  // sets its alpha near 0.3 from its next gaze shift on.
  XTestFakeMotionEvent(display, -1, 16 + 408 / 5, 682, 0);
  XTestFakeButtonEvent(display, 1, True, 0);
  XTestFakeButtonEvent(display, 1, False, 0);
  XFlush(display);
  std::smatch edit;
  const bool edited = wait_for([&] {
    const std::string text = read_file(log);
    return std::regex_search(text, edit, std::regex("console: seat a: alpha ([0-9.]+), beta 1.00, sigma 0.00 from its next gaze shift"));
  }, 20.0);
  // R stops the recording (the file is whole), R again starts a second one beside it.
  press(display, XK_r);
  const bool stopped = wait_for([&] { return read_file(log).find("console: t=") != std::string::npos &&
                                             read_file(log).find("recorded " + take_1) != std::string::npos; }, 20.0);
  press(display, XK_r);
  const bool restarted = wait_for([&] { return read_file(log).find("recording to " + take_2) != std::string::npos; }, 20.0);
  // Until the second take has a few frames in it.
  wait_for([&] { return std::filesystem::exists(take_2) && std::filesystem::file_size(take_2) > 20000; }, 20.0);
  cleanup();
  EXPECT_TRUE(stopped) << read_file(log);
  EXPECT_TRUE(restarted) << read_file(log);
  const mesen::broadcast::testing::Probed first = mesen::broadcast::testing::probe_mp4(take_1);
  const mesen::broadcast::testing::Probed second = mesen::broadcast::testing::probe_mp4(take_2);
  std::printf("takes: %s %zu frames, %s %zu frames\n", take_1.c_str(), first.frames.size(), take_2.c_str(), second.frames.size());
  EXPECT_GT(first.frames.size(), 0u);
  EXPECT_GT(second.frames.size(), 0u);
  // Each take its own sound, from its first frame on: about as long as its pictures (frames the
  // real clock dropped at its end make those a little shorter), never the whole show's.
  EXPECT_LE(second.audio_duration_s(), second.video_span_s() + 1.0);
  EXPECT_GE(second.audio_duration_s(), 0.5 * second.video_span_s());
  ASSERT_TRUE(edited) << read_file(log);
  std::printf("a click on seat a's alpha slider set it to %s\n", edit[1].str().c_str());
  EXPECT_NEAR(std::stod(edit[1]), 0.3, 0.06);
  // Kept for a look (the README's picture of the console comes from here).
  mesen::render::RgbaImage picture{kWidth, kHeight, std::vector<uint8_t>(size_t(kWidth) * kHeight * 4, 255)};
  for (size_t i = 0; i < after.rgb.size(); ++i)
    for (size_t c = 0; c < 3; ++c) picture.rgba[i * 4 + c] = after.rgb[i][c];
  mesen::render::write_png((dir / "console.png").string(), picture);
  std::printf("the console's screenshot: %s\n", (dir / "console.png").c_str());
  ASSERT_TRUE(said) << read_file(log);
  ASSERT_TRUE(changed) << "the program did not change after the cut";
  std::printf("after 4 and Space the program is most like preview %d (difference %.1f)\n", nearest + 1, nearest_difference);
  EXPECT_EQ(nearest, 3);  // closeup-a, the fourth camera
  EXPECT_TRUE(dissolving) << read_file(log);
  EXPECT_TRUE(dissolved) << "after 1 and Enter the program is most like preview " << dissolved_to + 1;
}

TEST(ProgramWindow, ShowsTheProgramAloneForAStreamingTool) {
  XServer x = start_x("program_window");
  ASSERT_NE(x.display, nullptr) << "Xvfb did not start: " << read_file((x.dir / "xvfb.log").string());
  const std::string log = (x.dir / "studio.log").string();
  const pid_t studio = spawn({MESEN_EXE, "studio", "--listen", "127.0.0.1:0", "--seconds", "120", "--rate", "30",
                              "--program-window", "640x360", "--program-camera", "twoshot"},
                             {"DISPLAY=" + x.name}, log);
  ASSERT_GT(studio, 0);
  // The window (at the screen's corner: Xvfb has no window manager) shows the two-shot whole.
  Screen screen;
  const bool shown = wait_for([&] {
    screen = screenshot(x.display);
    return share(screen, 0, 0, 640, 360, hoodie) > 0.01 && share(screen, 0, 0, 640, 360, suit) > 0.01;
  }, 60.0);
  const double guest = share(screen, 0, 0, 640, 360, hoodie), host = share(screen, 0, 0, 640, 360, suit);
  const double outside = share(screen, 640, 0, 640, 800, hoodie) + share(screen, 0, 360, 640, 440, suit);
  stop(x, studio);
  ASSERT_TRUE(shown) << read_file(log);
  std::printf("program window: the guest's hoodie on %.1f%%, the host's suit on %.1f%% of it\n", 100 * guest, 100 * host);
  EXPECT_EQ(outside, 0.0);  // nothing of the show beyond the window: no panels, no previews
  EXPECT_NE(read_file(log).find("program window 640x360"), std::string::npos) << read_file(log);
}

}  // namespace
