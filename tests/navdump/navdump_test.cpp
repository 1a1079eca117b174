// tandem navdump: raw files (single and concatenated packets, garbage, truncation) and
// pcap/pcapng captures written here (Ethernet and Linux cooked links, IPv4 fragments,
// unrelated traffic, a truncated record), through the library and the CLI.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "../support/process.hpp"
#include "tandem/ardrone/navdata_writer.hpp"
#include "tandem/navdump/navdump.hpp"

using namespace tandem;

namespace {
using Bytes = std::vector<uint8_t>;

Bytes fixture() {
  std::ifstream in(TANDEM_FIXTURE_DIR "/ardrone2-navdata-full.bin", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
Bytes demo_packet(uint32_t seq) {
  ardrone::NavdataWriter w(ardrone::state::kNavdataDemo, seq, 1);
  ardrone::DemoOption d;
  d.battery_percent = 77;
  d.altitude_mm = 640;
  w.demo(d);
  w.time(ardrone::TimeOption::from_us(5000000));
  return w.finish();
}
// One insert of a fixed-size array per field: byte-wise push_back here made g++ 12
// under ASan report a (false) -Wstringop-overflow in pcap().
void le(Bytes& b, uint32_t v, int n) {
  uint8_t bytes[4] = {};
  for (int i = 0; i < n && i < 4; ++i)
    bytes[i] = static_cast<uint8_t>(v >> (8 * i));
  b.insert(b.end(), bytes, bytes + std::min(n, 4));
}
void be(Bytes& b, uint32_t v, int n) {
  uint8_t bytes[4] = {};
  for (int i = 0; i < n && i < 4; ++i)
    bytes[i] = static_cast<uint8_t>(v >> (8 * (n - 1 - i)));
  b.insert(b.end(), bytes, bytes + std::min(n, 4));
}
void write_file(const std::string& path, const Bytes& b) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// IPv4/UDP packets (fragmented at a 1500-byte MTU), each with its link header.
std::vector<Bytes> udp_frames(const Bytes& payload, uint16_t sport, uint16_t dport, uint16_t id,
                              const Bytes& link, size_t chunk = 1480) {
  Bytes udp;
  be(udp, sport, 2);
  be(udp, dport, 2);
  be(udp, static_cast<uint32_t>(payload.size() + 8), 2);
  be(udp, 0, 2);
  udp.insert(udp.end(), payload.begin(), payload.end());
  std::vector<Bytes> frames;
  for (size_t off = 0; off < udp.size(); off += chunk) {
    const size_t n = std::min(chunk, udp.size() - off);
    const bool more = off + n < udp.size();
    Bytes f = link;
    be(f, 0x45, 1);
    be(f, 0, 1);
    be(f, static_cast<uint32_t>(20 + n), 2);
    be(f, id, 2);
    be(f, (more ? 0x2000u : 0u) | static_cast<uint32_t>(off / 8), 2);
    be(f, 64, 1);
    be(f, 17, 1);
    be(f, 0, 2);
    be(f, 0xC0A80101, 4);  // 192.168.1.1: only bytes in a file, nothing is sent
    be(f, 0xC0A80102, 4);
    f.insert(f.end(), udp.begin() + static_cast<std::ptrdiff_t>(off),
             udp.begin() + static_cast<std::ptrdiff_t>(off + n));
    frames.push_back(f);
  }
  return frames;
}
Bytes ethernet() {
  Bytes e(12, 0x02);
  be(e, 0x0800, 2);
  return e;
}
Bytes linux_sll() {
  Bytes s;
  be(s, 0, 2);  // packet type: to us
  be(s, 1, 2);  // ARPHRD_ETHER
  be(s, 6, 2);  // address length
  s.insert(s.end(), 8, 0x02);
  be(s, 0x0800, 2);  // protocol
  return s;
}

Bytes pcap(const std::vector<Bytes>& frames, bool truncate_last) {
  Bytes b;
  le(b, 0xA1B2C3D4, 4);
  le(b, 2, 2);
  le(b, 4, 2);
  le(b, 0, 4);
  le(b, 0, 4);
  le(b, 65535, 4);
  le(b, 1, 4);  // Ethernet
  uint32_t t = 1700000000;
  for (const auto& f : frames) {
    le(b, t++, 4);
    le(b, 250000, 4);
    le(b, static_cast<uint32_t>(f.size()), 4);
    le(b, static_cast<uint32_t>(f.size()), 4);
    b.insert(b.end(), f.begin(), f.end());
  }
  // erase, not resize(size - 10): g++ 12 at -O1 (asan preset) cannot see size >= 10 and
  // warns about resize's growing path (-Wstringop-overflow, a false positive).
  if (truncate_last) b.erase(b.end() - 10, b.end());
  return b;
}

Bytes pcapng(const std::vector<Bytes>& frames) {
  Bytes b;
  auto block = [&](uint32_t type, const Bytes& body) {
    Bytes padded = body;
    while (padded.size() % 4)
      padded.push_back(0);
    const uint32_t len = static_cast<uint32_t>(12 + padded.size());
    le(b, type, 4);
    le(b, len, 4);
    b.insert(b.end(), padded.begin(), padded.end());
    le(b, len, 4);
  };
  Bytes shb;
  le(shb, 0x1A2B3C4D, 4);
  le(shb, 1, 2);
  le(shb, 0, 2);
  le(shb, 0xFFFFFFFF, 4);
  le(shb, 0xFFFFFFFF, 4);
  block(0x0A0D0D0A, shb);
  Bytes idb;
  le(idb, 113, 2);  // LINKTYPE_LINUX_SLL
  le(idb, 0, 2);
  le(idb, 65535, 4);
  block(1, idb);
  for (const auto& f : frames) {
    Bytes epb;
    le(epb, 0, 4);
    le(epb, 0, 4);
    le(epb, 1000000, 4);
    le(epb, static_cast<uint32_t>(f.size()), 4);
    le(epb, static_cast<uint32_t>(f.size()), 4);
    epb.insert(epb.end(), f.begin(), f.end());
    block(6, epb);
  }
  return b;
}

size_t count(const std::string& s, const std::string& needle) {
  size_t n = 0;
  for (size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1))
    ++n;
  return n;
}
}  // namespace

TEST_CASE("a raw capture file decodes to JSON with every documented value", "[navdump]") {
  const auto s = navdump::split_raw(fixture());
  CHECK(s.errors.empty());
  REQUIRE(s.datagrams.size() == 1);
  ardrone::NavdataPacket p;
  const auto& d = s.datagrams[0];
  REQUIRE(ardrone::parse_navdata(d.bytes.data(), d.bytes.size(), &p) ==
          ardrone::NavdataError::None);
  const auto j = navdump::to_json("f.bin", 0, d, ardrone::NavdataError::None, p);
  CHECK(j["ok"] == true);
  CHECK(j["header"] == "0x55667788");
  CHECK(j["state"] == "0x4F8000D0");
  CHECK(j["state_bits"] ==
        nlohmann::json({"altitude_control", "command_ack", "camera_ready", "pic_version_ok",
                        "atcodec_thread_on", "navdata_thread_on", "video_thread_on",
                        "acquisition_thread_on", "com_watchdog"}));
  CHECK(j["sequence"] == 300711);
  CHECK(j["demo"]["ctrl_major"] == "landed");
  CHECK(j["demo"]["battery_percent"] == 50);
  CHECK(j["demo"]["theta_mdeg"] == 2974.0);
  CHECK(j["time"]["ms"] == 362979.125);
  CHECK(j["raw_measures"]["raw_accs"] == nlohmann::json({2040, 2036, 2528}));
  CHECK(j["raw_measures"]["raw_gyros"] == nlohmann::json({-23, 15, 0}));
  CHECK(j["raw_measures"]["vbat_raw_mv"] == 11686);
  CHECK(j.contains("phys_measures"));
  CHECK(j.contains("euler_angles"));
  CHECK(j.contains("altitude"));
  CHECK(j["checksum"]["stored"] == 46179);
  CHECK(j["checksum"]["valid"] == true);
  CHECK(j["options"].size() == 29);
  CHECK(j["options"][27]["name"] == "gps");
  const std::string csv = navdump::to_csv("f.bin", 0, d, ardrone::NavdataError::None, p);
  CHECK(csv.find("0x4F8000D0") != std::string::npos);
  const std::string header = navdump::csv_header();
  CHECK(std::count(csv.begin(), csv.end(), ',') == std::count(header.begin(), header.end(), ','));
}

TEST_CASE("concatenated raw packets: garbage and bad packets reported, good ones kept",
          "[navdump]") {
  Bytes b = fixture();
  const Bytes demo = demo_packet(9);
  b.insert(b.end(), demo.begin(), demo.end());
  for (uint8_t g : {1, 2, 3, 4, 5, 6, 7})
    b.push_back(g);
  Bytes bad = demo_packet(10);
  bad[40] ^= 0xFF;  // checksum mismatch
  b.insert(b.end(), bad.begin(), bad.end());
  const Bytes tail = demo_packet(11);
  b.insert(b.end(), tail.begin(), tail.begin() + 100);  // truncated
  const auto s = navdump::split_raw(b);
  REQUIRE(s.errors.size() == 1);
  CHECK(s.errors[0] ==
        "offset " + std::to_string(2120 + demo.size()) + ": 7 bytes that are not a navdata packet");
  REQUIRE(s.datagrams.size() == 4);
  std::vector<ardrone::NavdataError> e;
  for (const auto& d : s.datagrams) {
    ardrone::NavdataPacket p;
    e.push_back(ardrone::parse_navdata(d.bytes.data(), d.bytes.size(), &p));
  }
  CHECK(e[0] == ardrone::NavdataError::None);
  CHECK(e[1] == ardrone::NavdataError::None);
  CHECK(e[2] == ardrone::NavdataError::ChecksumMismatch);
  CHECK(e[3] != ardrone::NavdataError::None);
}

TEST_CASE("pcap: fragments reassembled, only navdata from port 5554, damage reported",
          "[navdump]") {
  std::vector<Bytes> frames;
  for (auto& f : udp_frames({1, 0, 0, 0}, 40000, 5554, 1, ethernet()))  // the wake-up
    frames.push_back(f);
  for (auto& f : udp_frames(fixture(), 5554, 40000, 2, ethernet()))  // 2 fragments
    frames.push_back(f);
  for (auto& f : udp_frames(Bytes(30, 7), 5556, 5556, 3, ethernet()))  // AT port
    frames.push_back(f);
  for (auto& f : udp_frames(demo_packet(5), 5554, 40000, 4, ethernet()))
    frames.push_back(f);
  for (auto& f : udp_frames(demo_packet(6), 5554, 40000, 5, ethernet()))
    frames.push_back(f);  // cut short below
  test::TempDir tmp("navdump");
  const std::string dir = tmp.path;
  write_file(dir + "/cap.pcap", pcap(frames, true));
  const auto s = navdump::read_source(dir + "/cap.pcap", 5554);
  CHECK(s.is_capture);
  REQUIRE(s.datagrams.size() == 2);
  CHECK(s.datagrams[0].bytes == fixture());
  CHECK(s.datagrams[0].frame == 3);
  CHECK(s.datagrams[0].time_s == Approx(1700000002.25));
  CHECK(s.datagrams[1].bytes == demo_packet(5));
  REQUIRE(s.errors.size() == 1);
  CHECK(s.errors[0].rfind("capture damaged after frame 5", 0) == 0);

  write_file(dir + "/cap.pcapng", pcapng(udp_frames(demo_packet(8), 5554, 40000, 9, linux_sll())));
  const auto ng = navdump::read_source(dir + "/cap.pcapng", 5554);
  CHECK(ng.errors.empty());
  REQUIRE(ng.datagrams.size() == 1);
  CHECK(ng.datagrams[0].bytes == demo_packet(8));
}

TEST_CASE("tandem navdump: bad inputs named, exit 1, every good packet printed", "[navdump]") {
  test::TempDir tmp("navdump-cli");
  const std::string dir = tmp.path;
  write_file(dir + "/good.bin", fixture());
  Bytes bad = demo_packet(3);
  bad[20] ^= 1;
  write_file(dir + "/bad.bin", bad);
  std::vector<Bytes> frames = udp_frames(demo_packet(4), 5554, 40000, 1, ethernet());
  write_file(dir + "/cap.pcap", pcap(frames, false));
  std::string out;
  int rc = test::run_command({TANDEM_CLI_BIN, "navdump", dir + "/good.bin", dir + "/bad.bin",
                              dir + "/missing.bin", dir + "/cap.pcap"},
                             &out);
  CHECK(rc == 1);
  CHECK(out.find("tandem navdump: " + dir +
                 "/bad.bin: packet 0 (offset 0, 180 bytes): checksum mismatch") !=
        std::string::npos);
  CHECK(out.find("tandem navdump: " + dir + "/missing.bin: cannot open") != std::string::npos);
  std::string dir_out;
  CHECK(test::run_command({TANDEM_CLI_BIN, "navdump", dir}, &dir_out) == 1);
  CHECK(dir_out.find(dir + ": is a directory, not a file") != std::string::npos);
  CHECK(count(out, "{\"file\":") == 3);
  CHECK(count(out, "\"ok\":true") == 2);
  CHECK(count(out, "\"ok\":false") == 1);
  CHECK(out.find("\"vbat_raw_mv\":11686") != std::string::npos);

  rc = test::run_command({TANDEM_CLI_BIN, "navdump", "--csv", dir + "/good.bin", dir + "/cap.pcap"},
                         &out);
  CHECK(rc == 0);
  CHECK(out.rfind("file,index,", 0) == 0);
  CHECK(count(out, "\n") == 3);
}

TEST_CASE("pcap: many tiny fragments in a hostile order are reassembled in linear time",
          "[navdump][safety]") {
  // A 64 000-byte datagram in 8-byte fragments: the last one first, so the old code
  // rebuilt the datagram on each of the 8 000 that followed.
  Bytes payload(64000 - 8);
  for (size_t i = 0; i < payload.size(); ++i)
    payload[i] = static_cast<uint8_t>(i * 13);
  std::vector<Bytes> frames = udp_frames(payload, 5554, 40000, 7, ethernet(), 8);
  REQUIRE(frames.size() == 8000);
  std::rotate(frames.begin(), frames.end() - 1, frames.end());
  frames.insert(frames.begin() + 100, frames[5]);  // a duplicate is harmless
  test::TempDir tmp("navdump-frag");
  write_file(tmp.path + "/frag.pcap", pcap(frames, false));
  const auto s = navdump::read_source(tmp.path + "/frag.pcap", 5554);
  REQUIRE(s.datagrams.size() == 1);
  CHECK(s.datagrams[0].bytes == payload);
  CHECK(s.errors.empty());
  // Each byte stored once and copied out once.
  CHECK(s.reassembly_bytes_copied <= 2 * 64000 + 8);
}

TEST_CASE("raw input is read with a cap, a directory is named", "[navdump][safety]") {
  const auto zero = navdump::read_source("/dev/zero", 5554, 1u << 20);
  CHECK_FALSE(zero.readable);
  REQUIRE(zero.errors.size() == 1);
  CHECK(zero.errors[0].rfind("larger than 1 MiB", 0) == 0);
  test::TempDir tmp("navdump-dir");
  const auto dir = navdump::read_source(tmp.path, 5554);
  CHECK_FALSE(dir.readable);
  REQUIRE(dir.errors.size() == 1);
  CHECK(dir.errors[0] == "is a directory, not a file");
}

TEST_CASE("tandem navdump: nothing decoded is a failure, not an empty success", "[navdump]") {
  test::TempDir tmp("navdump-none");
  const std::string dir = tmp.path;
  // Navdata sent from 5554, but the user asks for another port; and AT traffic only.
  write_file(dir + "/nav.pcap",
             pcap(udp_frames(demo_packet(4), 5554, 40000, 1, ethernet()), false));
  write_file(dir + "/at.pcap", pcap(udp_frames(Bytes(30, 7), 5556, 5556, 2, ethernet()), false));
  std::string out;
  CHECK(test::run_command({TANDEM_CLI_BIN, "navdump", "--port", "5555", dir + "/nav.pcap"}, &out) ==
        1);
  CHECK(out.find(dir + "/nav.pcap: no UDP datagrams from port 5555") != std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "navdump", "--csv", dir + "/at.pcap"}, &out) == 1);
  CHECK(out.find(dir + "/at.pcap: no UDP datagrams from port 5554") != std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "navdump", dir + "/nav.pcap"}, &out) == 0);
}

TEST_CASE("navdump CSV: one column per value, no vectors in a cell", "[navdump]") {
  const auto s = navdump::split_raw(fixture());
  REQUIRE(s.datagrams.size() == 1);
  ardrone::NavdataPacket p;
  const auto& d = s.datagrams[0];
  REQUIRE(ardrone::parse_navdata(d.bytes.data(), d.bytes.size(), &p) ==
          ardrone::NavdataError::None);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ','))
      cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  };
  const auto names = split(navdump::csv_header());
  const auto cells = split(navdump::to_csv("f.bin", 0, d, ardrone::NavdataError::None, p));
  REQUIRE(cells.size() == names.size());
  std::map<std::string, std::string> row;
  for (size_t i = 0; i < names.size(); ++i) {
    INFO(names[i] << " = '" << cells[i] << "'");
    CHECK(cells[i].find(' ') == std::string::npos);
    row[names[i]] = cells[i];
  }
  // The fixture's values (the JSON test above has the same ones as arrays).
  CHECK(row["raw_acc_x"] == "2040");
  CHECK(row["raw_acc_y"] == "2036");
  CHECK(row["raw_acc_z"] == "2528");
  CHECK(row["raw_gyro_x"] == "-23");
  CHECK(row["raw_gyro_z"] == "0");
  CHECK(row["vbat_raw_mv"] == "11686");
  CHECK(!row["phys_acc_z_mg"].empty());
  CHECK(!row["phys_gyro_z_deg_s"].empty());
  CHECK(row["option_count"] == "29");
  CHECK(row["checksum_valid"] == "1");
  // A packet without those options still has every column.
  const Bytes demo = demo_packet(2);
  const auto ds = navdump::split_raw(demo);
  REQUIRE(ds.datagrams.size() == 1);
  ardrone::NavdataPacket q;
  REQUIRE(ardrone::parse_navdata(demo.data(), demo.size(), &q) == ardrone::NavdataError::None);
  CHECK(
      split(navdump::to_csv("d.bin", 0, ds.datagrams[0], ardrone::NavdataError::None, q)).size() ==
      names.size());
}
