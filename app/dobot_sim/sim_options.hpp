// dobot-sim's options (core/base/option_spec.hpp), declared once: the parser, the usage and
// `--help` (and so the man page, through help2man) are built from them. The defaults shown are
// dobot/sim_session.hpp's, sim_engine.hpp's and sim_faults.hpp's.
#pragma once

#include <vector>

#include "core/base/option_spec.hpp"

namespace suiboku::sim {

constexpr OptionSpec count_option(std::string_view flag, std::string_view help) {
  return {.flag = flag,
          .kind = OptionKind::Integer,
          .value_name = "N",
          .range = {1, 1e15, 0, 1},
          .default_text = "never",
          .help = help};
}

inline constexpr OptionSpec kLinkOption = path_option(
    "--link", "PATH", "also make PATH a symbolic link to the pseudo-terminal, a fixed port name");
inline constexpr OptionSpec kCalibrationOption = path_option(
    "--calibration", "FILE", "the calibration whose sheet and stones the arm paints on");
inline constexpr OptionSpec kBrushOption = path_option(
    "--brush", "FILE",
    "the arm's own truth: its brush's width curve, tip, lag, paper plane and ink stones, which "
    "the planner does not know (default: the calibration inverted)");
inline constexpr OptionSpec kPaperOption =
    path_option("--paper", "OUT.png", "write the painted paper at the end");
inline constexpr OptionSpec kDpiOption{.flag = "--dpi",
                                       .value_name = "D",
                                       .range = {10, 1200, 150, 1},
                                       .help = "the paper picture's resolution"};
inline constexpr OptionSpec kPhotoOption =
    path_option("--photo", "OUT.jpg", "write the paper as a phone would photograph it, at the end");
inline constexpr OptionSpec kPhotoTiltOption{.flag = "--photo-tilt",
                                             .value_name = "DEG",
                                             .unit = "deg",
                                             .range = {0, 60, 12, 1},
                                             .help = "the photo's camera tilt from straight above"};
inline constexpr OptionSpec kTraceOption =
    path_option("--trace", "OUT.json", "write every executed command as JSON at the end");
inline constexpr OptionSpec kTimeScaleOption{
    .flag = "--time-scale",
    .value_name = "X",
    .range = {0.01, 10000, 1, 100},
    .help = "run the queue X times faster than the real arm"};
inline constexpr OptionSpec kQueueOption{.flag = "--queue",
                                         .kind = OptionKind::Integer,
                                         .value_name = "N",
                                         .range = {1, 1024, 32, 1},
                                         .help = "the command queue's slots (the Magician has 32)"};
inline constexpr OptionSpec kQueueFullOption{
    .flag = "--queue-full",
    .kind = OptionKind::Choice,
    .value_name = "MODE",
    .choices = "no-ack|ack-drop",
    .default_text = "no-ack",
    .help =
        "what a full queue does with one more command: leave it unanswered, or answer and "
        "drop it"};
inline constexpr OptionSpec kDropRateOption{
    .flag = "--drop-rate",
    .value_name = "P",
    .range = {0, 0.5, 0, 100},
    .help = "each byte, either way, is lost with probability P"};
inline constexpr OptionSpec kCorruptRateOption{
    .flag = "--corrupt-rate",
    .value_name = "P",
    .range = {0, 0.5, 0, 100},
    .help = "each byte, either way, has a bit flipped with probability P"};
inline constexpr OptionSpec kCorruptGapOption{
    .flag = "--corrupt-gap",
    .kind = OptionKind::Integer,
    .value_name = "BYTES",
    .range = {0, 1e6, 32, 1},
    .help = "at least this many bytes between two flipped bits"};
inline constexpr OptionSpec kReplyDelayOption{
    .flag = "--reply-delay",
    .kind = OptionKind::Text,
    .value_name = "MIN_MS[:MAX_MS]",
    .unit = "ms",
    .range = {0, 60000, 0, 1},
    .default_text = "0",
    .help = "each reply waits a random time in [MIN_MS, MAX_MS]"};
inline constexpr OptionSpec kDisconnectAfterOption =
    count_option("--disconnect-after", "hang up after N queued commands, as a pulled cable");
inline constexpr OptionSpec kAlarmAfterOption =
    count_option("--alarm-after", "raise an alarm after N queued commands");
inline constexpr OptionSpec kAlarmCodeOption{
    .flag = "--alarm-code",
    .kind = OptionKind::Integer,
    .value_name = "C",
    .range = {0, 255, 0x50, 1},
    .help = "the alarm raised (0x50, 80: a lost step on joint 1)"};
inline constexpr OptionSpec kSeedOption{.flag = "--seed",
                                        .kind = OptionKind::Integer,
                                        .value_name = "S",
                                        .range = {0, 1e15, 1, 1},
                                        .help = "the faults', the paper's and the bristles' seed"};

inline const std::vector<const OptionSpec*>& sim_options() {
  static const std::vector<const OptionSpec*> all{
      &kLinkOption,        &kCalibrationOption, &kBrushOption,      &kPaperOption,
      &kDpiOption,         &kPhotoOption,       &kPhotoTiltOption,  &kTraceOption,
      &kTimeScaleOption,   &kQueueOption,       &kQueueFullOption,  &kDropRateOption,
      &kCorruptRateOption, &kCorruptGapOption,  &kReplyDelayOption, &kDisconnectAfterOption,
      &kAlarmAfterOption,  &kAlarmCodeOption,   &kSeedOption};
  return all;
}

}  // namespace suiboku::sim
