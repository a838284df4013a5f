#include "common/dds/section_filter.hpp"

#include <cstdlib>
#include <cstring>

#include <fastdds/dds/topic/IContentFilter.hpp>

#include "common/dds/filter_gate.hpp"

namespace mf::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

thread_local bool t_making_reader_filters = false;

// A filter a writer keeps for a remote reader closes its type's gate when made, changed or deleted (filter_gate.hpp);
// a reader's own (made under ReaderSideFilters, on the service's thread) is nobody's race. Deleted: the factory
// closes the gate before `delete`, never a destructor, which would wait out the write in flight with the filter
// half destroyed and the write calling its evaluate() (tried: "pure virtual method called", the contract case).
class GatedFilter : public fdds::IContentFilter {
 public:
  explicit GatedFilter(const char* type_name)
      : gate_(t_making_reader_filters ? nullptr : &filter_gate(type_name)) {
    close_gate();
  }
  void close_gate() {
    if (gate_) gate_->close();
  }

 private:
  FilterGate* gate_;
};

class SectionFilter final : public GatedFilter {
 public:
  SectionFilter(const char* type_name, uint16_t section) : GatedFilter(type_name), section_(section) {}
  void set(uint16_t section) {
    close_gate();
    section_ = section;
  }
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
  ReturnCode_t create_content_filter(const char*, const char* type_name, const fdds::TopicDataType*, const char*,
                                     const ParameterSeq& parameters, fdds::IContentFilter*& filter) override {
    if (parameters.length() < 1 || !parameters[0]) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    char* end = nullptr;
    const long id = std::strtol(parameters[0], &end, 10);
    if (end == parameters[0] || id < 0 || id > 65535) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    if (filter) {
      static_cast<SectionFilter*>(filter)->set(static_cast<uint16_t>(id));
    } else {
      filter = new SectionFilter(type_name, static_cast<uint16_t>(id));
    }
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, fdds::IContentFilter* filter) override {
    static_cast<SectionFilter*>(filter)->close_gate();
    delete static_cast<SectionFilter*>(filter);
    return ReturnCode_t::RETCODE_OK;
  }
};

// The byte after section_id (CDR: a boolean is byte-aligned) is CoilFeedback's `report` flag.
class SectionReportFilter final : public GatedFilter {
 public:
  explicit SectionReportFilter(const char* type_name) : GatedFilter(type_name) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const eprosima::fastrtps::rtps::GUID_t&) const override {
    if (payload.length < 7 || !payload.data) return true;
    return payload.data[6] != 0;
  }
};

class SectionReportFilterFactory : public fdds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char*, const char* type_name, const fdds::TopicDataType*, const char*,
                                     const ParameterSeq&, fdds::IContentFilter*& filter) override {
    if (!filter) filter = new SectionReportFilter(type_name);
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, fdds::IContentFilter* filter) override {
    static_cast<SectionReportFilter*>(filter)->close_gate();
    delete static_cast<SectionReportFilter*>(filter);
    return ReturnCode_t::RETCODE_OK;
  }
};

}  // namespace

ReaderSideFilters::ReaderSideFilters() : was_(t_making_reader_filters) { t_making_reader_filters = true; }
ReaderSideFilters::~ReaderSideFilters() { t_making_reader_filters = was_; }

fdds::IContentFilterFactory& section_filter_factory() {
  static SectionFilterFactory factory;
  return factory;
}

fdds::IContentFilterFactory& section_report_filter_factory() {
  static SectionReportFilterFactory factory;
  return factory;
}

}  // namespace mf::dds
