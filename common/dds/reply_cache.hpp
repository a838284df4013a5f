#pragma once
// A service's memory of the commands it answered lately, by (sender, request id): a client that heard no answer
// sends the same command again (its reply may have gone out before the client's reader was matched, and replies are
// volatile), and the service answers the repeat with the first answer instead of carrying the command out twice.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mf::dds {

struct CachedReply {
  bool accepted = false;
  std::string message;
};

class ReplyCache {
 public:
  explicit ReplyCache(size_t capacity = 64) : capacity_(capacity) {}
  // The answer given to this command before, if it is a repeat.
  std::optional<CachedReply> find(const std::string& sender, uint64_t request_id) const {
    for (const auto& e : entries_)
      if (e.request_id == request_id && e.sender == sender) return e.reply;
    return std::nullopt;
  }
  void remember(const std::string& sender, uint64_t request_id, CachedReply reply) {
    if (entries_.size() < capacity_) entries_.push_back({sender, request_id, std::move(reply)});
    else entries_[next_++ % capacity_] = {sender, request_id, std::move(reply)};
  }

 private:
  struct Entry {
    std::string sender;
    uint64_t request_id = 0;
    CachedReply reply;
  };
  size_t capacity_;
  size_t next_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace mf::dds
