#include "dobot/resync_padding.hpp"

#include <array>

#include "core/base/error.hpp"
#include "dobot/protocol.hpp"

namespace suiboku::dobot {
namespace {

constexpr std::size_t kPadding = kMaxLen + 4;

std::vector<std::uint8_t> padding(std::uint8_t p1, std::uint8_t p2, std::uint8_t p) {
  std::vector<std::uint8_t> pad(kPadding, p);
  pad[0] = p1;
  pad[1] = p2;
  return pad;
}

// Whether the device's parser finds any frame in `form` followed by `pad`.
bool completes(const std::vector<std::uint8_t>& form, const std::vector<std::uint8_t>& pad) {
  FrameParser parser;
  parser.feed(form);
  parser.feed(pad);
  return parser.next().has_value();
}

bool guards(const std::vector<std::vector<std::uint8_t>>& forms,
            const std::vector<std::uint8_t>& pad) {
  for (const auto& form : forms)
    if (completes(form, pad)) return false;
  return true;
}

// Candidate byte values: anything but the sync byte, small values first.
std::vector<std::uint8_t> candidates() {
  std::vector<std::uint8_t> out;
  for (int v = 1; v < 256; ++v)
    if (v != kSync) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

}  // namespace

std::vector<std::vector<std::uint8_t>> damaged_forms(std::span<const std::uint8_t> frame) {
  std::vector<std::vector<std::uint8_t>> out;
  const std::size_t n = frame.size();
  const auto without = [&](std::size_t a, std::size_t b) {
    std::vector<std::uint8_t> f;
    for (std::size_t i = 0; i < n; ++i)
      if (i != a && i != b) f.push_back(frame[i]);
    return f;
  };
  for (std::size_t a = 0; a < n; ++a) {
    out.push_back(without(a, n));
    for (std::size_t b = a + 1; b < n; ++b) out.push_back(without(a, b));
  }
  if (n > 2)
    for (int bit = 0; bit < 8; ++bit)
      for (const int mask : {1 << bit, bit < 7 ? 3 << bit : 0}) {
        if (!mask) continue;
        std::vector<std::uint8_t> f(frame.begin(), frame.end());
        f[2] = static_cast<std::uint8_t>(f[2] ^ mask);
        out.push_back(f);
      }
  return out;
}

std::vector<std::uint8_t> resync_padding(std::span<const std::uint8_t> sent) {
  // A damaged form that parses as a frame by itself was accepted before any padding: no padding
  // can change that (the checksum's own limit, docs/dobot-protocol.md).
  std::vector<std::vector<std::uint8_t>> forms;
  for (auto& form : damaged_forms(sent))
    if (!completes(form, {})) forms.push_back(std::move(form));
  const std::vector<std::uint8_t> values = candidates();
  // A constant padding first (drops inside it then change nothing), then a different first byte,
  // then different first two.
  for (const std::uint8_t p : values)
    if (const auto pad = padding(p, p, p); guards(forms, pad)) return pad;
  for (const std::uint8_t p : values)
    for (const std::uint8_t p1 : values)
      if (const auto pad = padding(p1, p, p); guards(forms, pad)) return pad;
  for (const std::uint8_t p : std::array<std::uint8_t, 4>{0x01, 0x55, 0x7F, 0xC3})
    for (const std::uint8_t p1 : values)
      for (const std::uint8_t p2 : values)
        if (const auto pad = padding(p1, p2, p); guards(forms, pad)) return pad;
  throw Error("no resync padding guards a frame of " + std::to_string(sent.size()) + " bytes");
}

}  // namespace suiboku::dobot
