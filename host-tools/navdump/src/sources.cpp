#include <pcap/pcap.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <tuple>

#include "tandem/navdump/navdump.hpp"

namespace tandem::navdump {

namespace {
uint16_t le16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
uint16_t be16(const uint8_t* p) {
  return static_cast<uint16_t>((p[0] << 8) | p[1]);
}
uint32_t be32(const uint8_t* p) {
  return (static_cast<uint32_t>(p[0]) << 24) | (static_cast<uint32_t>(p[1]) << 16) |
         (static_cast<uint32_t>(p[2]) << 8) | p[3];
}

bool magic_at(const std::vector<uint8_t>& b, size_t o) {
  return o + 4 <= b.size() && b[o] == 0x88 && b[o + 1] == 0x77 && b[o + 2] == 0x66 &&
         (b[o + 3] == 0x55);
}

// Length of the packet starting at `o` by walking its options, or 0 with *why set.
size_t walk(const std::vector<uint8_t>& b, size_t o, std::string* why) {
  if (b.size() - o < ardrone::kHeaderSize + ardrone::kChecksumSize) {
    *why = "truncated packet (" + std::to_string(b.size() - o) + " bytes)";
    return 0;
  }
  size_t off = o + ardrone::kHeaderSize;
  while (true) {
    if (b.size() - off < 4) {
      *why = "truncated packet: ends inside the options";
      return 0;
    }
    const uint16_t tag = le16(&b[off]);
    const uint16_t size = le16(&b[off + 2]);
    if (size < 4) {
      *why = "option " + std::to_string(tag) + " at offset " + std::to_string(off) + " has size " +
             std::to_string(size);
      return 0;
    }
    if (size > b.size() - off) {
      *why = "truncated packet: option " + std::to_string(tag) + " runs past the end of the file";
      return 0;
    }
    off += size;
    if (tag == ardrone::tag::kChecksum) return off - o;
  }
}
}  // namespace

bool looks_like_capture(const std::vector<uint8_t>& h) {
  if (h.size() < 4) return false;
  const uint32_t m = be32(h.data());
  return m == 0xA1B2C3D4u || m == 0xD4C3B2A1u || m == 0xA1B23C4Du || m == 0x4D3CB2A1u ||
         m == 0x0A0D0D0Au;  // pcap (us/ns, both byte orders), pcapng section header
}

Source split_raw(const std::vector<uint8_t>& b) {
  Source s;
  size_t o = 0;
  while (o < b.size()) {
    if (!magic_at(b, o)) {
      size_t next = o + 1;
      while (next < b.size() && !magic_at(b, next))
        ++next;
      s.errors.push_back("offset " + std::to_string(o) + ": " + std::to_string(next - o) +
                         " bytes that are not a navdata packet");
      o = next;
      continue;
    }
    std::string why;
    const size_t n = walk(b, o, &why);
    if (n == 0) {
      // Keep the broken packet as a record (its header still decodes), then resync.
      size_t next = o + 1;
      while (next < b.size() && !magic_at(b, next))
        ++next;
      Datagram d;
      d.bytes.assign(b.begin() + static_cast<std::ptrdiff_t>(o),
                     b.begin() + static_cast<std::ptrdiff_t>(next));
      d.offset = o;
      s.datagrams.push_back(std::move(d));
      o = next;
      continue;
    }
    Datagram d;
    d.bytes.assign(b.begin() + static_cast<std::ptrdiff_t>(o),
                   b.begin() + static_cast<std::ptrdiff_t>(o + n));
    d.offset = o;
    s.datagrams.push_back(std::move(d));
    o += n;
  }
  return s;
}

namespace {
struct FragKey {
  uint32_t src, dst;
  uint16_t id;
  bool operator<(const FragKey& o) const {
    return std::tie(src, dst, id) < std::tie(o.src, o.dst, o.id);
  }
};
// One datagram's fragments. `prefix` is how far the bytes from offset 0 are contiguous;
// each part is absorbed into it once, and the datagram is copied out once when complete,
// so reassembly is linear in the bytes captured (rebuilding it on every fragment was
// quadratic on crafted captures).
struct Fragments {
  std::map<uint32_t, std::vector<uint8_t>> parts;  // offset -> bytes (first copy kept)
  uint32_t total = 0;                              // known once the last fragment is seen
  uint32_t prefix = 0;
  uint32_t scan_from = 0;  // parts below this offset are absorbed into prefix
};
constexpr uint32_t kMaxDatagram = 65535;      // what an IPv4 length field can describe
constexpr size_t kMaxPendingDatagrams = 256;  // incomplete ones at once; oldest dropped

// Adds a fragment; returns true when the datagram is complete.
bool add_fragment(Fragments& f, uint32_t off, const uint8_t* p, uint32_t n, bool more,
                  uint64_t* copied) {
  if (off + n > kMaxDatagram) return false;
  if (!more) f.total = off + n;
  const bool fresh = f.parts.emplace(off, std::vector<uint8_t>(p, p + n)).second;
  if (fresh) *copied += n;
  // Below scan_from is inside the contiguous prefix already: only its end can extend it.
  if (fresh && off < f.scan_from) f.prefix = std::max(f.prefix, off + n);
  for (auto it = f.parts.lower_bound(f.scan_from); it != f.parts.end() && it->first <= f.prefix;
       ++it) {
    f.prefix = std::max<uint32_t>(f.prefix, it->first + static_cast<uint32_t>(it->second.size()));
    f.scan_from = it->first + 1;
  }
  return f.total != 0 && f.prefix >= f.total;
}

std::vector<uint8_t> assemble(const Fragments& f, uint64_t* copied) {
  std::vector<uint8_t> whole(f.total);
  for (const auto& [o, bytes] : f.parts) {
    if (o >= f.total) continue;
    const size_t n = std::min<size_t>(bytes.size(), f.total - o);
    std::copy(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n), whole.begin() + o);
    *copied += n;
  }
  return whole;
}

// The IPv4 packet inside a link-layer frame, or nullptr.
const uint8_t* ip_of(int linktype, const uint8_t* p, uint32_t n, uint32_t* ip_len) {
  uint32_t off = 0;
  uint16_t proto = 0x0800;
  switch (linktype) {
    case DLT_EN10MB:
      if (n < 14) return nullptr;
      proto = be16(p + 12);
      off = 14;
      while ((proto == 0x8100 || proto == 0x88A8) && n >= off + 4) {
        proto = be16(p + off + 2);
        off += 4;
      }
      break;
    case DLT_LINUX_SLL:
      if (n < 16) return nullptr;
      proto = be16(p + 14);
      off = 16;
      break;
#ifdef DLT_LINUX_SLL2
    case DLT_LINUX_SLL2:
      if (n < 20) return nullptr;
      proto = be16(p);
      off = 20;
      break;
#endif
    case DLT_NULL:
    case DLT_LOOP: {
      if (n < 4) return nullptr;
      const uint32_t fam_le =
          static_cast<uint32_t>(p[0] | (p[1] << 8) | (p[2] << 16) | (p[3] << 24));
      if (fam_le != 2 && be32(p) != 2) return nullptr;  // AF_INET
      off = 4;
      break;
    }
    case DLT_RAW:
#ifdef DLT_IPV4
    case DLT_IPV4:
#endif
    case 101:  // LINKTYPE_RAW as stored in files
      off = 0;
      break;
    default:
      return nullptr;
  }
  if (proto != 0x0800 || n <= off) return nullptr;
  *ip_len = n - off;
  return p + off;
}

// The datagrams of one capture: UDP from `port`, IPv4 fragments reassembled.
class CaptureReader {
 public:
  CaptureReader(Source* s, uint16_t port) : s_(*s), port_(port) {}

  // One captured frame (number `frame`, from 1; link type `linktype`) at capture time t (s).
  void frame(int linktype, const pcap_pkthdr& h, const u_char* data, size_t frame, double t) {
    frame_ = frame;
    if (h.caplen < h.len) {
      error(": only " + std::to_string(h.caplen) + " of " + std::to_string(h.len) +
            " bytes captured (snap length)");
    }
    uint32_t ip_len = 0;
    const uint8_t* ip = ip_of(linktype, data, h.caplen, &ip_len);
    if (!ip || ip_len < 20 || (ip[0] >> 4) != 4) return;
    const uint32_t ihl = (ip[0] & 0x0Fu) * 4u;
    const uint32_t total = std::min<uint32_t>(be16(ip + 2), ip_len);
    if (ihl < 20 || total < ihl || ip[9] != 17) return;
    const uint16_t frag = be16(ip + 6);
    const bool more = (frag & 0x2000) != 0;
    const uint32_t frag_off = (frag & 0x1FFFu) * 8u;
    if (!more && frag_off == 0) {
      udp(ip + ihl, total - ihl, t);
    } else {
      fragment(ip, ip + ihl, total - ihl, frag_off, more, t);
    }
  }

  // What is left over at the end: datagrams some fragments of which never came.
  void finish() {
    for (const auto& [k, f] : pending_)
      s_.errors.push_back("incomplete IPv4 fragments of datagram id " + std::to_string(k.id));
  }

 private:
  void error(const std::string& what) {
    s_.errors.push_back("frame " + std::to_string(frame_) + what);
  }

  // A fragment: collected until every byte of the datagram is there.
  void fragment(const uint8_t* ip, const uint8_t* payload, uint32_t plen, uint32_t frag_off,
                bool more, double t) {
    const FragKey key{be32(ip + 12), be32(ip + 16), be16(ip + 4)};
    if (pending_.size() >= kMaxPendingDatagrams && pending_.find(key) == pending_.end()) {
      error(": more than " + std::to_string(kMaxPendingDatagrams) +
            " incomplete fragmented datagrams; fragment dropped");
      return;
    }
    Fragments& f = pending_[key];
    if (!add_fragment(f, frag_off, payload, plen, more, &s_.reassembly_bytes_copied)) return;
    const std::vector<uint8_t> whole = assemble(f, &s_.reassembly_bytes_copied);
    pending_.erase(key);
    udp(whole.data(), static_cast<uint32_t>(whole.size()), t);
  }

  // A whole UDP datagram of n bytes: kept when it comes from the navdata port.
  void udp(const uint8_t* u, uint32_t n, double t) {
    if (n < 8) return;
    const uint16_t sport = be16(u), ulen = be16(u + 4);
    if (sport != port_) return;
    if (ulen < 8 || ulen > n) {
      error(": bad UDP length");
      return;
    }
    Datagram d;
    d.bytes.assign(u + 8, u + ulen);
    d.time_s = t;
    d.frame = frame_;
    s_.datagrams.push_back(std::move(d));
  }

  Source& s_;
  uint16_t port_;
  size_t frame_ = 0;
  std::map<FragKey, Fragments> pending_;
};
}  // namespace

Source read_capture(const std::string& path, uint16_t port) {
  Source s;
  s.is_capture = true;
  char errbuf[PCAP_ERRBUF_SIZE] = {};
  pcap_t* pc = pcap_open_offline(path.c_str(), errbuf);
  if (!pc) {
    s.readable = false;
    s.errors.push_back(std::string("not a readable capture: ") + errbuf);
    return s;
  }
  const int linktype = pcap_datalink(pc);
  CaptureReader reader(&s, port);
  pcap_pkthdr* h = nullptr;
  const u_char* data = nullptr;
  size_t frame = 0;
  int rc;
  while ((rc = pcap_next_ex(pc, &h, &data)) == 1) {
    ++frame;
    const double t = static_cast<double>(h->ts.tv_sec) + static_cast<double>(h->ts.tv_usec) * 1e-6;
    reader.frame(linktype, *h, data, frame, t);
  }
  if (rc == -1) {
    s.errors.push_back("capture damaged after frame " + std::to_string(frame) + ": " +
                       pcap_geterr(pc));
  }
  reader.finish();
  pcap_close(pc);
  return s;
}

Source read_source(const std::string& path, uint16_t port, size_t max_bytes) {
  auto unreadable = [](const std::string& why) {
    Source s;
    s.readable = false;
    s.errors.push_back(why);
    return s;
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return unreadable("is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return unreadable("cannot open");
  // Read in chunks up to the cap: a device or pipe (/dev/zero) has no size to check.
  std::vector<uint8_t> bytes;
  std::vector<char> chunk(1 << 16);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + in.gcount());
    if (bytes.size() >= 4 && looks_like_capture(bytes)) return read_capture(path, port);
    if (bytes.size() > max_bytes)
      return unreadable("larger than " + std::to_string(max_bytes >> 20) +
                        " MiB: not a raw navdata file (captures are streamed, any size)");
  }
  if (in.bad()) return unreadable("read error");
  if (looks_like_capture(bytes)) return read_capture(path, port);
  Source s = split_raw(bytes);
  if (bytes.empty()) s.errors.push_back("empty file");
  return s;
}

}  // namespace tandem::navdump
