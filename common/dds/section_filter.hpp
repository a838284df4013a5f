#pragma once
// A content filter on the leading uint16 key of a sample (section_id of mf/coil_targets and mf/coil_feedback,
// mover_id of mf/pose, mf/reference, mf/sensor/camera): it reads the key straight from the serialized sample. Fast DDS 2.9's default SQL filter evaluates through
// DynamicData; with eight sections at 1 kHz its filtered readers received well under half their samples. Every
// MagFloor participant registers this one, so writers filter for their readers.
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace mf::dds {

inline constexpr const char* kSectionFilterClass = "MAGFLOOR_SECTION";
// mf/coil_feedback's section reports only (its `report` flag, right after section_id): what the controller reads.
inline constexpr const char* kSectionReportFilterClass = "MAGFLOOR_SECTION_REPORTS";

// While one lives, the filters this thread's factories make are a reader's own (its ContentFilteredTopic's), not a
// writer's for a remote reader: they take no part in the writer's filter gate (filter_gate.hpp).
class ReaderSideFilters {
 public:
  ReaderSideFilters();
  ~ReaderSideFilters();
  ReaderSideFilters(const ReaderSideFilters&) = delete;
  ReaderSideFilters& operator=(const ReaderSideFilters&) = delete;

 private:
  bool was_;
};

// Expression: "section_id = %0" or "mover_id = %0" (the class reads the leading key whatever its name); parameter 0:
// the id.
eprosima::fastdds::dds::IContentFilterFactory& section_filter_factory();
// Expression: "report = TRUE"; no parameters.
eprosima::fastdds::dds::IContentFilterFactory& section_report_filter_factory();

}  // namespace mf::dds
