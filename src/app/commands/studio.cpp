// `mesen studio`: the show's authority, which the participants join (mesen participant --studio).
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "showrender/show_moment.hpp"
#include "studio/address.hpp"
#include "studio/studio_run.hpp"

namespace mesen::app {
namespace {

struct Args {
  std::string listen = "127.0.0.1:7480";
  std::string show = "mesen";
  std::string secret_file;
  std::string conversation = bundled_conversation_path();
  std::uint64_t seed = 1;
  std::optional<double> seconds;
};

void run(const Args& a) {
  StudioOptions o;
  const HostPort hp = parse_host_port("--listen", a.listen, true);
  o.listen_host = hp.host;
  o.port = hp.port;
  o.show = check_show_name("--show", a.show);
  if (!a.secret_file.empty()) o.secret = read_secret_file(a.secret_file);
  o.conversation = a.conversation;
  o.seed = a.seed;
  o.seconds = a.seconds;
  run_studio(o);
}

}  // namespace

void add_studio_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("studio", "The show's authority: the participants join it over the network");
  cmd->footer(
      "Listens for `mesen participant --studio HOST:PORT`, gives each performer a seat (the same one again\n"
      "when they come back), takes their tracking and, 90 times a second, sends every participant every\n"
      "seat's state: the body its performer sent and the face from the studio's gaze and voice. The audio\n"
      "is the studio's: for now a conversation file (channel k is seat k's mic); a seat nobody has joined\n"
      "sits and talks as in the file. Without --secret-file it listens on this machine only; with one\n"
      "(a file holding a long random passphrase, the same on every participant's PC), a participant proves\n"
      "it knows the secret without sending it, and every packet after is authenticated. Runs until Ctrl-C\n"
      "or --seconds, then prints what it sent, received and refused.");
  cmd->add_option("--listen", args->listen, "HOST:PORT to listen on (127.0.0.1 without a secret; * for every address; port 0: any free one)")
      ->capture_default_str();
  cmd->add_option("--show", args->show, "the show's name, which participants join by")->capture_default_str();
  cmd->add_option("--secret-file", args->secret_file, "a file whose first line is the show's passphrase (16 characters or more)");
  cmd->add_option("--conversation", args->conversation, "the studio's audio: channel k = seat k's mic")->capture_default_str();
  cmd->add_option("--seed", args->seed, "the gaze's random seed")->check(cli::seed_value())->capture_default_str();
  cmd->add_option("--seconds", args->seconds, "end after this long")->check(cli::finite_in(0.1, 1e7));
  cli::examples(cmd, {"mesen studio --seconds 60",
                      "mesen studio --listen '*:7480' --secret-file ~/.config/mesen/show.secret"});
  cmd->callback([args] { run(*args); });
}

}  // namespace mesen::app
