#include "common/dds/command_client.hpp"

#include <algorithm>
#include <thread>

#include "common/dds/clock.hpp"

namespace mf::dds {

CommandClient::CommandClient(Participant& participant)
    : sender_(participant.name()),
      commands_(participant, kCommandTopic),
      replies_(participant, kCommandReplyTopic),
      next_id_(static_cast<uint64_t>(wall_ns())) {}

std::vector<CommandAnswer> CommandClient::send(const CommandRequest& r, int expected, std::chrono::milliseconds timeout) {
  std::vector<CommandAnswer> answers;
  const auto until = std::chrono::steady_clock::now() + timeout;
  if (!commands_.wait_for_readers(expected, timeout)) return answers;
  // Replies are reliable and volatile: a service's reply writer must have matched this reader before it answers.
  // Every service that reads commands writes replies; wait for as many, then a moment for the rest of discovery.
  // At most half the timeout: the answers need the rest.
  const auto matched_by = std::chrono::steady_clock::now() + timeout / 2;
  while (replies_.matched() < commands_.matched() && std::chrono::steady_clock::now() < matched_by)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (!sent_before_) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  sent_before_ = true;
  mf::msg::Command cmd;
  cmd.request_id(++next_id_);
  cmd.sender(sender_);
  cmd.target_service(r.target_service);
  cmd.mover_id(static_cast<int16_t>(r.mover_id));
  cmd.section_id(static_cast<int16_t>(r.section_id));
  cmd.kind(r.kind);
  for (int a = 0; a < 6; ++a) {
    cmd.values()[a] = r.values[a];
    cmd.axis_mask()[a] = r.axis_mask[a];
  }
  cmd.text(r.text);
  cmd.stamp().measured_ns(wall_ns());
  cmd.stamp().published_ns(wall_ns());
  commands_.write(cmd);
  // A reply written before that service's reply writer had matched this reader is lost (volatile): the same command
  // (same request id) goes out again every kResendEvery until everyone answered, and a service answers a repeat
  // from its ReplyCache without doing it twice. Each responder counts once.
  auto last_sent = std::chrono::steady_clock::now();
  while (static_cast<int>(answers.size()) < expected && std::chrono::steady_clock::now() < until) {
    replies_.wait_for_data(std::chrono::milliseconds(50));
    mf::msg::CommandReply reply;
    while (replies_.take(reply)) {
      if (reply.request_id() != cmd.request_id()) continue;
      const std::string message = reply.message().to_string();
      if (!reply.accepted() && (message == "not this section" || message == "not this mover")) continue;
      const std::string responder = reply.responder().to_string();
      const bool seen = std::any_of(answers.begin(), answers.end(), [&](const auto& a) { return a.responder == responder; });
      if (!seen) answers.push_back({responder, reply.accepted(), message});
    }
    if (static_cast<int>(answers.size()) < expected && std::chrono::steady_clock::now() - last_sent > kResendEvery) {
      cmd.stamp().published_ns(wall_ns());
      commands_.write(cmd);
      last_sent = std::chrono::steady_clock::now();
    }
  }
  return answers;
}

}  // namespace mf::dds
