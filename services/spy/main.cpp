// magfloor-spy (./magfloor spy): what every participant of a MagFloor domain says, from any host.
//   magfloor-spy                      interactive: a prompt with history (help lists the commands)
//   magfloor-spy topics verbose       one-shot: any command of the prompt, then exit
//   magfloor-spy show mf/pose --count 5 --where 'position_m[2] > 0.005' --json
//   magfloor-spy health --watch       one line per change of a topic's state
// Exit codes: 0 done, 1 nothing to show (no such topic, no sample in time), 2 bad command line or filter.
#include <poll.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fastrtps/config.h>
#include <fmt/format.h>

#include "common/config/loader.hpp"
#include "common/dds/clock.hpp"
#include "common/introspection/spy.hpp"
#include "common/service/dds_options.hpp"
#include "common/service/fastdds_log.hpp"

namespace {

using namespace std::chrono_literals;
using mf::introspection::Spy;
using mf::introspection::SpyError;

std::atomic<bool> g_interrupted{false};
void on_sigint(int) { g_interrupted = true; }

struct Options {
  mf::dds::ParticipantOptions participant;
  std::string topics;
  std::string where;
  bool json = false;
  size_t count = 1;
  double wait_s = 1.5;      // discovery before a one-shot answer
  double window_s = 1.5;    // rate measurement before a one-shot topics verbose / health
  double duration_s = 0;    // echo / health --watch: stop after this long (0: until interrupted)
  bool watch = false;
  std::vector<std::string> words;
};

constexpr const char* kHelp = R"(commands (Fast DDS Spy's, plus health):
  participants                   name, GUID, DDS vendor, whether its endpoints announced type information, host,
                                 process and address of every participant
  writers | readers              every data writer / reader: topic, participant, type, QoS
  mismatches                     every writer and reader of a topic whose QoS do not match, and why (a foreign
                                 writer that offers less than the floor's readers ask for)
  topics [verbose]               topics with writers and readers; verbose adds the measured rate (Hz), instances,
                                 samples lost and where the type came from (discovered or compiled-in)
  show TOPIC [N] | show all [N]  the next N samples (default 1), field by field
  echo TOPIC                     samples as they come, until Enter (one-shot: until Ctrl-C or --duration)
  health [--watch]               every topic of deploy/topics.textproto: expected vs measured rate, deadline misses
                                 (the spy's and the services' own), lost samples, liveliness changes, age of the
                                 last sample; flags NO WRITER / NOT RECEIVED / TIMED OUT / RATE LOW
  filter                         show the filters
  filter topic PATTERN           select topics: comma-separated globs, e.g. 'mf/pose,mf/controller/*'
  filter where EXPRESSION        only samples that match, e.g. 'position_m[2] > 0.005 and mover_id = 0'
  filter clear                   select everything again
  json on|off                    print JSON instead of text
  version | help | quit
)";

bool enter_pressed() {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0) return false;
  std::string line;
  std::getline(std::cin, line);
  return true;
}

class Session {
 public:
  Session(Spy& spy, Options& o, bool interactive) : spy_(spy), o_(o), interactive_(interactive) {}

  // Returns the exit code of the command; false in `quit` when the session should end.
  int run(const std::vector<std::string>& w, bool& quit) {
    if (w.empty()) return 0;
    const std::string& c = w[0];
    const bool verbose = w.size() > 1 && w[1] == "verbose";
    if (c == "quit" || c == "exit") { quit = true; return 0; }
    if (c == "help") { std::cout << kHelp; return 0; }
    if (c == "version") {
      std::cout << fmt::format("magfloor-spy {} (Fast DDS {}); type printing from discovered DynamicTypes, "
                               "the project's IDL compiled in as a fallback\n", MAGFLOOR_VERSION, FASTRTPS_VERSION_STR);
      return 0;
    }
    if (c == "participants") { std::cout << spy_.participants_text(o_.json); return 0; }
    if (c == "writers" || c == "readers") { std::cout << spy_.endpoints_text(c == "writers", o_.json); return 0; }
    if (c == "mismatches") { std::cout << spy_.mismatches_text(o_.json); return 0; }
    if (c == "topics") {
      if (verbose) measure();
      std::cout << spy_.topics_text(verbose, o_.json);
      return 0;
    }
    if (c == "show" || c == "echo") return show(w);
    if (c == "health") return health(w);
    if (c == "filter") return filter(w);
    if (c == "json" && w.size() == 2) { o_.json = w[1] == "on"; return 0; }
    std::cerr << "unknown command '" << c << "' (help lists them)\n";
    return 2;
  }

 private:
  void measure() {
    // Subscribe, let a window of samples arrive, subscribe to what showed up meanwhile.
    spy_.tap_topics();
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(interactive_ ? 1.0 : o_.window_s);
    while (std::chrono::steady_clock::now() < end && !g_interrupted) {
      std::this_thread::sleep_for(100ms);
      spy_.tap_topics();
    }
  }

  int show(const std::vector<std::string>& w) {
    if (w.size() < 2) { std::cerr << w[0] << " needs a topic (or all)\n"; return 2; }
    const bool echo = w[0] == "echo";
    size_t count = echo ? 0 : o_.count;
    if (!echo && w.size() > 2 && w[2] != "verbose") count = std::stoul(w[2]);
    const auto start = std::chrono::steady_clock::now();
    const double limit_s = echo ? o_.duration_s : std::max(o_.wait_s, 5.0);
    auto keep_going = [&] {
      if (g_interrupted) return false;
      if (interactive_ && echo && enter_pressed()) return false;
      return limit_s <= 0 || std::chrono::steady_clock::now() - start < std::chrono::duration<double>(limit_s);
    };
    if (interactive_ && echo) std::cout << "(press Enter to stop)\n";
    // A topic may need a moment for its writer's type to be discovered.
    for (;;) {
      try {
        const size_t printed = spy_.show(w[1], count, o_.json, keep_going, std::cout);
        if (printed == 0 && count > 0) {
          std::cerr << "no sample of " << w[1] << " arrived\n";
          return 1;
        }
        return 0;
      } catch (const SpyError& e) {
        if (!keep_going() || std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o_.wait_s)) {
          std::cerr << e.what() << "\n";
          return std::string(e.what()).rfind("filter", 0) == 0 ? 2 : 1;
        }
        std::this_thread::sleep_for(100ms);
      }
    }
  }

  int health(const std::vector<std::string>& w) {
    const bool watch = o_.watch || (w.size() > 1 && w[1] == "--watch");
    measure();
    if (!watch) {
      std::cout << spy_.health_text(o_.json);
      return 0;
    }
    // A line per change of state, checked every 2 ms: a stopped 1 kHz stream is flagged within its timeout.
    std::map<std::string, mf::diagnostics::TopicState> last;
    const auto start = std::chrono::steady_clock::now();
    int64_t last_tap_ns = 0;
    while (!g_interrupted && (o_.duration_s <= 0 || std::chrono::steady_clock::now() - start <
                                                        std::chrono::duration<double>(o_.duration_s))) {
      if (interactive_ && enter_pressed()) break;
      if (mf::dds::monotonic_ns() - last_tap_ns > 500'000'000) {
        spy_.tap_topics();
        last_tap_ns = mf::dds::monotonic_ns();
      }
      for (const auto& row : spy_.health_rows()) {
        auto [it, fresh] = last.try_emplace(row.expected.topic, row.verdict.state);
        if (!fresh && it->second == row.verdict.state) continue;
        std::cout << fmt::format("{:.3f} {} {}{}{}\n", static_cast<double>(mf::dds::wall_ns()) * 1e-9,
                                 row.expected.topic, fresh ? "" : std::string(mf::diagnostics::topic_state_name(it->second)) + " -> ",
                                 mf::diagnostics::topic_state_name(row.verdict.state),
                                 row.verdict.reason.empty() ? "" : ": " + row.verdict.reason);
        it->second = row.verdict.state;
      }
      std::cout.flush();
      std::this_thread::sleep_for(2ms);
    }
    return 0;
  }

  int filter(const std::vector<std::string>& w) {
    if (w.size() == 1) {
      std::cout << "topics: " << (spy_.topic_filter().empty() ? "(all)" : spy_.topic_filter().text()) << "\n"
                << "where:  " << (spy_.content_filter().empty() ? "(every sample)" : spy_.content_filter().expression())
                << "\n";
      return 0;
    }
    std::string rest;
    for (size_t i = 2; i < w.size(); ++i) rest += (i > 2 ? " " : "") + w[i];
    if (w[1] == "clear") {
      spy_.set_topic_filter({});
      spy_.set_content_filter({});
    } else if (w[1] == "topic") {
      spy_.set_topic_filter(mf::diagnostics::TopicPattern(rest));
    } else if (w[1] == "where") {
      try {
        spy_.set_content_filter(mf::diagnostics::ContentFilter(rest));
      } catch (const mf::diagnostics::FilterError& e) {
        std::cerr << e.what() << "\n";
        return 2;
      }
    } else {
      std::cerr << "filter topic PATTERN | filter where EXPRESSION | filter clear\n";
      return 2;
    }
    return 0;
  }

  Spy& spy_;
  Options& o_;
  bool interactive_;
};

// Words of a prompt line. Quoted text ('...' or "...") stays in one word, quotes kept: filter expressions take
// text literals.
std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  char quote = 0;
  for (char ch : line) {
    if (quote) {
      word += ch;
      if (ch == quote) quote = 0;
    } else if (ch == '\'' || ch == '"') {
      quote = ch;
      word += ch;
    } else if (std::isspace(static_cast<unsigned char>(ch))) {
      if (!word.empty()) words.push_back(word), word.clear();
    } else {
      word += ch;
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

int interactive(Session& session) {
  const char* home = std::getenv("HOME");
  const std::string history = std::string(home ? home : ".") + "/.magfloor_spy_history";
  read_history(history.c_str());
  std::cout << "magfloor-spy: type help for the commands, quit to leave\n";
  int rc = 0;
  bool quit = false;
  while (!quit) {
    g_interrupted = false;
    char* line = readline("magfloor-spy> ");
    if (!line) break;
    std::string text(line);
    std::free(line);
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    add_history(text.c_str());
    rc = session.run(split_words(text), quit);
  }
  write_history(history.c_str());
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"magfloor-spy: participants, topics, rates, health and samples of a MagFloor DDS domain"};
  mf::service::add_dds_options(app, o.participant, "spy");
  app.add_option("--topics", o.topics, "only these topics: comma-separated globs");
  app.add_option("--where", o.where, "only samples matching this expression");
  app.add_flag("--json", o.json, "JSON output");
  app.add_option("--count", o.count, "show: samples to print")->capture_default_str();
  app.add_option("--wait", o.wait_s, "seconds of discovery before a one-shot command answers")->capture_default_str();
  app.add_option("--window", o.window_s, "seconds of samples before rates are printed")->capture_default_str();
  app.add_option("--duration", o.duration_s, "echo, health --watch: stop after this many seconds");
  app.add_flag("--watch", o.watch, "health: print every change of a topic's state");
  app.add_option("command", o.words, "a command and its arguments (none: interactive)");
  app.allow_extras(false);
  CLI11_PARSE(app, argc, argv);
  signal(SIGINT, on_sigint);
  mf::service::route_fastdds_log_to_spdlog(false);

  try {
    mf::introspection::SpyOptions options;
    options.participant = o.participant;
    options.participant.name = "spy/" + std::to_string(getpid());
    options.participant.tool = true;  // shares no memory with the services (participant.hpp)
    Spy spy(options);
    spy.set_topic_filter(mf::diagnostics::TopicPattern(o.topics));
    spy.set_content_filter(mf::diagnostics::ContentFilter(o.where));
    Session session(spy, o, o.words.empty());
    if (o.words.empty()) return interactive(session);
    // Listings answer after a discovery period; show and echo wait (up to --wait) for their topic themselves.
    if (o.words[0] != "show" && o.words[0] != "echo") std::this_thread::sleep_for(std::chrono::duration<double>(o.wait_s));
    bool quit = false;
    return session.run(o.words, quit);
  } catch (const mf::diagnostics::FilterError& e) {
    std::fprintf(stderr, "magfloor-spy: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "magfloor-spy: %s\n", e.what());
    return 2;
  }
}
