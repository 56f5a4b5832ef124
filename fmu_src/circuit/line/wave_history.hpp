// The characteristics a line's ends sent over the last delay: the samples at the
// communication points, read back linearly interpolated at t - T (Krus et al. 1990: the
// wave that leaves one end at t - T arrives at the other at t).
//
// A sample holds, for each end, the wave it sends into the line, w = c + 2 Zc m = 2 p - c
// (m the mass flow into the line there). Before the first sample the line was at rest (or
// in steady flow) for ever: the waves then have their initial values.
#pragma once

#include <deque>
#include <span>
#include <vector>

namespace gp::circuit {

struct WaveSample {
  double time = 0.0;  // s
  double fromA = 0.0;  // Pa, the wave end a sends towards b
  double fromB = 0.0;  // Pa, the wave end b sends towards a
};

// One linear piece of the waves over [begin, end]: the values just after begin and just
// before end (the waves jump at the start, from the initial ones to the first sample).
struct WavePiece {
  double begin = 0.0, end = 0.0;
  WaveSample first, last;
};

class WaveHistory {
 public:
  WaveHistory() = default;
  // The waves before startTime (no sample yet).
  WaveHistory(double startTime, double initialFromA, double initialFromB);

  // Appends a sample later than the last one (std::logic_error otherwise).
  void append(const WaveSample& sample);
  // Drops the samples no query at or after `earliestQuery` needs (keeps the last one
  // at or before it).
  void forgetBefore(double earliestQuery);
  // The waves at `time`, linear between the samples around it; at or after the last
  // sample, the last sample (a caller asks there only within rounding of its time, see
  // TransmissionLine); before the start, the initial waves. `next`, if given, is taken as
  // one more sample after the last (a tentative one: the present inputs).
  WaveSample at(double time, const WaveSample* next = nullptr) const;
  // The waves over [from, to] (from < to) as linear pieces, split at the samples and
  // the start.
  std::vector<WavePiece> pieces(double from, double to) const;
  // d/dt of the waves just after `time` (the slope of the segment that starts at or
  // contains it; 0 before the start and beyond the last sample and `next`).
  WaveSample slopeAfter(double time, const WaveSample* next = nullptr) const;

  std::size_t size() const { return samples_.size(); }
  // Every number, for an FMU state (bitwise), and back (std::invalid_argument for a
  // sequence that is no history: wrong length, times not increasing).
  std::vector<double> serialize() const;
  static WaveHistory deserialize(std::span<const double> values);

 private:
  double startTime_ = 0.0;
  WaveSample initial_;
  std::deque<WaveSample> samples_;
};

}  // namespace gp::circuit
