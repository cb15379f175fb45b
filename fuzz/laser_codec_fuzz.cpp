// The seed laser protocol's decoder (io/protocol/laser_codec.hpp,
// docs/protocol.md section 10) on arbitrary bytes. Input: one byte of
// options (bit 0: a scan exists; bits 1-7: how the stream is cut into
// pieces), then the request bytes an OA client sends. Must hold:
//   - the replies are well-formed: a sequence of RDY (4 bytes), PRM (44), DAT
//     (16 + 4 N, N the scan's beams) and ERR (8, code 1-3) replies, one per
//     whole 4-byte request up to and including the first unknown one, after
//     which the session closes and answers nothing;
//   - the replies do not depend on how the stream was cut into pieces;
//   - decodeParams reads any 44 bytes or refuses them, and reads back what
//     encodeParams wrote.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "asvsim/io/protocol/laser_codec.hpp"

namespace lp = asvsim::laser_protocol;

namespace {

// checks `out` against the requests in `in` (what the session must have answered)
void checkReplies(std::string_view in, const std::string& out, bool have_scan, std::size_t beams) {
  std::size_t o = 0;
  bool initialised = false;
  for (std::size_t i = 0; i + 4 <= in.size(); i += 4) {
    const std::uint32_t code = lp::readU32(in.data() + i);
    if (o + 4 > out.size()) std::abort();  // a request without a reply
    const std::uint32_t reply = lp::readU32(out.data() + o);
    std::size_t len = 0;
    std::uint32_t want_error = 0;
    if (code == lp::kRequestInit) {
      initialised = true;
      if (reply != lp::kReplyReady) std::abort();
      len = 4;
    } else if (code == lp::kRequestParams) {
      if (!initialised) want_error = 2;
      else if (reply != lp::kReplyParams) std::abort();
      len = 4 + lp::kLaserParamsBytes;
    } else if (code == lp::kRequestData) {
      if (!initialised) want_error = 2;
      else if (!have_scan) want_error = 3;
      else if (reply != lp::kReplyData || lp::readU32(out.data() + o + 4) != beams) std::abort();
      len = lp::kDataHeaderBytes + 4 * beams;
    } else {
      want_error = 1;
    }
    if (want_error != 0) {
      len = 8;
      if (reply != lp::kReplyError || o + 8 > out.size() || lp::readU32(out.data() + o + 4) != want_error) std::abort();
    }
    o += len;
    if (o > out.size()) std::abort();
    if (want_error == 1) break;  // the session closes: nothing more
  }
  if (o != out.size()) std::abort();  // bytes that answer nothing
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t options = data[0];
  const std::string_view in(reinterpret_cast<const char*>(data + 1), size - 1);

  asvsim::LaserScan scan;
  const bool have_scan = (options & 1) != 0;
  if (have_scan) {
    scan.stamp_ns = 123'456'789;
    for (std::uint32_t k = 0; k < 1081; ++k) scan.ranges_mm.push_back(1000 + k);
  }
  const lp::LaserParamsWire params;

  // the whole stream at once
  lp::LaserSession whole(params);
  const std::string out = whole.feed(in, have_scan ? &scan : nullptr);
  checkReplies(in, out, have_scan, scan.ranges_mm.size());

  // the same stream cut into pieces of 1 to 128 bytes
  const std::size_t piece = 1 + (options >> 1);
  lp::LaserSession cut(params);
  std::string out_cut;
  for (std::size_t i = 0; i < in.size(); i += piece)
    out_cut += cut.feed(in.substr(i, piece), have_scan ? &scan : nullptr);
  if (out_cut != out || cut.closeAfterReply() != whole.closeAfterReply()) std::abort();

  // decodeParams on the input's first 44 bytes, and on a reply it encoded
  lp::LaserParamsWire p;
  if (in.size() >= 44) (void)lp::decodeParams(in.substr(0, 44), p);
  if (!lp::decodeParams(lp::encodeParams(params), p) || p.num_laser_data != params.num_laser_data) std::abort();
  return 0;
}
