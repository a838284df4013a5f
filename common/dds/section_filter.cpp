#include "common/dds/section_filter.hpp"

#include <cstdlib>
#include <cstring>

#include <fastdds/dds/topic/IContentFilter.hpp>

namespace mf::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

class SectionFilter final : public fdds::IContentFilter {
 public:
  explicit SectionFilter(uint16_t section) : section_(section) {}
  void set(uint16_t section) { section_ = section; }
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const eprosima::fastrtps::rtps::GUID_t&) const override {
    // 4 bytes of encapsulation header, then section_id, the struct's first member.
    if (payload.length < 6 || !payload.data) return true;
    const bool little = payload.data[1] & 0x01;
    const uint16_t id = little ? static_cast<uint16_t>(payload.data[4] | (payload.data[5] << 8))
                               : static_cast<uint16_t>((payload.data[4] << 8) | payload.data[5]);
    return id == section_;
  }

 private:
  uint16_t section_;
};

class SectionFilterFactory : public fdds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char*, const char*, const fdds::TopicDataType*, const char*,
                                     const ParameterSeq& parameters, fdds::IContentFilter*& filter) override {
    if (parameters.length() < 1 || !parameters[0]) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    char* end = nullptr;
    const long id = std::strtol(parameters[0], &end, 10);
    if (end == parameters[0] || id < 0 || id > 65535) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    if (filter) {
      static_cast<SectionFilter*>(filter)->set(static_cast<uint16_t>(id));
    } else {
      filter = new SectionFilter(static_cast<uint16_t>(id));
    }
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, fdds::IContentFilter* filter) override {
    delete static_cast<SectionFilter*>(filter);
    return ReturnCode_t::RETCODE_OK;
  }
};

// The byte after section_id (CDR: a boolean is byte-aligned) is CoilFeedback's `report` flag.
class SectionReportFilter final : public fdds::IContentFilter {
 public:
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const eprosima::fastrtps::rtps::GUID_t&) const override {
    if (payload.length < 7 || !payload.data) return true;
    return payload.data[6] != 0;
  }
};

class SectionReportFilterFactory : public fdds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char*, const char*, const fdds::TopicDataType*, const char*,
                                     const ParameterSeq&, fdds::IContentFilter*& filter) override {
    if (!filter) filter = new SectionReportFilter();
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, fdds::IContentFilter* filter) override {
    delete static_cast<SectionReportFilter*>(filter);
    return ReturnCode_t::RETCODE_OK;
  }
};

}  // namespace

fdds::IContentFilterFactory& section_filter_factory() {
  static SectionFilterFactory factory;
  return factory;
}

fdds::IContentFilterFactory& section_report_filter_factory() {
  static SectionReportFilterFactory factory;
  return factory;
}

}  // namespace mf::dds
