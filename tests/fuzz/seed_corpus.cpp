// Writes one valid Vicon datagram and one valid laser frame into the fuzz corpus directory given.
#include <cstdio>
#include <cstring>
#include <string>

#include "common/sensing/laser_codec.hpp"
#include "common/sensing/vicon_codec.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  uint8_t buf[1024];
  mf::sensing::ViconFrame v;
  v.frame_number = 7;
  v.count = 2;
  std::strcpy(v.objects[0].name.data(), "mover0");
  std::strcpy(v.objects[1].name.data(), "mover1");
  v.objects[0].translation_mm[0] = 12.5;
  const size_t nv = mf::sensing::encode_vicon(v, buf, sizeof buf);
  if (FILE* f = std::fopen((std::string(argv[1]) + "/seed_vicon").c_str(), "wb")) {
    std::fwrite(buf, 1, nv, f);
    std::fclose(f);
  }
  mf::sensing::LaserDatagram l;
  l.frame_number = 9;
  const size_t nl = mf::sensing::encode_laser(l, buf, sizeof buf);
  if (FILE* f = std::fopen((std::string(argv[1]) + "/seed_laser").c_str(), "wb")) {
    std::fwrite(buf, 1, nl, f);
    std::fclose(f);
  }
  return 0;
}
