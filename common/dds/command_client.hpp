#pragma once
// Sends one mf/command and collects the mf/command/reply answers to it: what magfloorctl does for an operator and
// what the controller does to run the amplifiers' self-test and enable their drives (§3.2, §3.4.1). Blocking:
// for command-line and sequencing threads, never a real-time one.
#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "commandPubSubTypes.h"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"

namespace mf::dds {

struct CommandRequest {
  std::string target_service;  // role name or "*"
  int mover_id = -1;
  int section_id = -1;
  mf::msg::CommandKind kind = mf::msg::CMD_PING;
  std::array<double, 6> values{};
  std::array<bool, 6> axis_mask{};
  std::string text;
};

struct CommandAnswer {
  std::string responder;
  bool accepted = false;
  std::string message;
};

class CommandClient {
 public:
  explicit CommandClient(Participant& participant);
  // Waits up to `timeout` for `expected` command readers to match, sends, and gathers answers until `expected`
  // came (answers "not this section" / "not this mover" are not counted) or the timeout passed, sending the same
  // command again every kResendEvery meanwhile (services answer a repeat without acting on it twice).
  std::vector<CommandAnswer> send(const CommandRequest& request, int expected, std::chrono::milliseconds timeout);
  int matched_services() const { return commands_.matched(); }
  static constexpr std::chrono::milliseconds kResendEvery{700};

 private:
  std::string sender_;
  Writer<mf::msg::CommandPubSubType> commands_;
  Reader<mf::msg::CommandReplyPubSubType> replies_;
  uint64_t next_id_;
  bool sent_before_ = false;
};

}  // namespace mf::dds
