// magfloor-qos-table: the QoS a foreign participant must offer and may ask for on each of the floor's topics, from
// deploy/topics.textproto and deploy/qos/magfloor_qos.xml (common/introspection/qos_table.hpp); Markdown, as in
// docs/interop/QOS.md, or JSON.
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/config/loader.hpp"
#include "common/dds/participant.hpp"
#include "common/introspection/qos_table.hpp"

int main(int argc, char** argv) {
  CLI::App app{"magfloor-qos-table: per topic, the QoS another vendor's writers must offer and its readers may ask for"};
  bool json = false;
  std::string out_file, qos_file = mf::dds::default_qos_file(), topics_file = mf::config::default_topic_table_file();
  app.add_flag("--json", json, "JSON instead of Markdown");
  app.add_option("--out", out_file, "write it to this file (default: standard output)");
  app.add_option("--qos-file", qos_file, "the Fast DDS XML profiles")->capture_default_str();
  app.add_option("--topics", topics_file, "the topic table")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    mf::dds::load_qos_profiles(qos_file);
    const auto rows = mf::introspection::qos_table(mf::config::load_topic_table(topics_file));
    const std::string text =
        json ? mf::introspection::qos_table_json(rows).dump(2) + "\n" : mf::introspection::qos_table_markdown(rows);
    if (out_file.empty()) {
      std::cout << text;
    } else if (!(std::ofstream(out_file) << text)) {
      std::cerr << "magfloor-qos-table: could not write " << out_file << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "magfloor-qos-table: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
