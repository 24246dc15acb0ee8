// The bytes a client sends before a resync marker (dobot/client.hpp), chosen so that they can never
// complete a damaged frame into a valid one.
//
// After a lost reply the device's parser may sit inside the last frame it was sent: a frame that
// lost bytes on the wire (it waits for as many as it lacks) or whose Len byte was corrupted (it
// waits for more than the frame has). Whatever comes next completes that frame, and the protocol's
// checksum is an 8-bit sum: a frame that lost one 0x00 byte and is completed by a 0x00 keeps its
// sum and passes, so padding with zeros turns a truncated command into a corrupted one the device
// executes. The padding here is one byte value p (never the sync byte 0xAA, so nothing starts a new
// frame inside it), and the first two bytes p1, p2 may differ; they are chosen by running the
// device's own parser (FrameParser, the vendor's resync rules) over every damaged form of `sent` —
// any one or two bytes dropped, any one or two adjacent bits of Len flipped — followed by the
// padding: no damaged form may yield a frame. The padding is long enough (kMaxLen + 4 bytes) to
// finish the longest frame a corrupted Len can announce.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace suiboku::dobot {

// `sent`: the bytes of the last frame sent since the device last answered. Throws Error if no
// padding exists (it always does for frames of at most 23 bytes, the longest the client sends).
std::vector<std::uint8_t> resync_padding(std::span<const std::uint8_t> sent);

// Each damaged form of `frame` the padding guards against (for tests and the docs' figures).
std::vector<std::vector<std::uint8_t>> damaged_forms(std::span<const std::uint8_t> frame);

}  // namespace suiboku::dobot
