#include "common/service/fastdds_log.hpp"

#include <memory>

#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>

namespace mf::service {
namespace {

// Messages Fast DDS 2.9 logs in ordinary operation, not worth an operator's attention: the shared-memory
// buffer notice on normal traffic (upstream issue 6206), a reader unmatching a deleted writer at shutdown, and
// the SQL content filter's cleanup complaint when type objects are registered, and data that reaches a
// participant while its reader is still being created, and the type lookup service registering a type it has
// already registered (seen in the spy when more than one peer answers for a type it was not built with; a
// registration that really conflicts fails the spy's own TopicTap with a reason).
constexpr const char* kBenign[] = {"segment_size may be insufficient", "Automatically unmatching on ~WriterProxy",
                                   "Error deleting DynamicData", "Data received when NO readers are listening",
                                   "Another type with the same name"};

class SpdlogConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    using eprosima::fastdds::dds::Log;
    for (const char* benign : kBenign)
      if (entry.message.find(benign) != std::string::npos) return;
    const auto level = entry.kind == Log::Kind::Error ? spdlog::level::err
                       : entry.kind == Log::Kind::Warning ? spdlog::level::warn
                                                          : spdlog::level::debug;
    spdlog::log(level, "fastdds [{}] {}", entry.context.category ? entry.context.category : "", entry.message);
  }
};

}  // namespace

void route_fastdds_log_to_spdlog(bool warnings) {
  using eprosima::fastdds::dds::Log;
  Log::ClearConsumers();
  Log::RegisterConsumer(std::make_unique<SpdlogConsumer>());
  Log::SetVerbosity(warnings ? Log::Kind::Warning : Log::Kind::Error);
}

}  // namespace mf::service
