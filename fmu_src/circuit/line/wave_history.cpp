#include "circuit/line/wave_history.hpp"

#include <cmath>
#include <stdexcept>

namespace gp::circuit {
namespace {

WaveSample lerp(const WaveSample& a, const WaveSample& b, double time) {
  const double u = (time - a.time) / (b.time - a.time);
  return {time, a.fromA + u * (b.fromA - a.fromA), a.fromB + u * (b.fromB - a.fromB)};
}

WaveSample slope(const WaveSample& a, const WaveSample& b, double time) {
  const double dt = b.time - a.time;
  return {time, (b.fromA - a.fromA) / dt, (b.fromB - a.fromB) / dt};
}

}  // namespace

WaveHistory::WaveHistory(double startTime, double initialFromA, double initialFromB)
    : startTime_(startTime), initial_{startTime, initialFromA, initialFromB} {}

void WaveHistory::append(const WaveSample& sample) {
  if (!samples_.empty() && !(sample.time > samples_.back().time))
    throw std::logic_error("wave history: a sample must be later than the last one");
  if (samples_.empty() && sample.time < startTime_)
    throw std::logic_error("wave history: a sample before the start");
  samples_.push_back(sample);
}

void WaveHistory::forgetBefore(double earliestQuery) {
  while (samples_.size() >= 2 && samples_[1].time <= earliestQuery) samples_.pop_front();
}

WaveSample WaveHistory::at(double time, const WaveSample* next) const {
  if (time < startTime_ || samples_.empty()) {
    if (samples_.empty() && next && time >= next->time) return {time, next->fromA, next->fromB};
    return {time, initial_.fromA, initial_.fromB};
  }
  if (time < samples_.front().time)
    throw std::logic_error("wave history: a query before the oldest sample kept");
  const WaveSample& last = samples_.back();
  if (time >= last.time) {
    if (next && time >= next->time) return {time, next->fromA, next->fromB};
    if (next) return lerp(last, *next, time);
    return {time, last.fromA, last.fromB};
  }
  // The first sample later than `time`; the deque holds about one delay of samples.
  std::size_t k = samples_.size() - 1;
  while (samples_[k - 1].time > time) --k;
  return lerp(samples_[k - 1], samples_[k], time);
}

WaveSample WaveHistory::slopeAfter(double time, const WaveSample* next) const {
  if (time < startTime_ || samples_.empty()) return {time, 0.0, 0.0};
  if (time < samples_.front().time)
    throw std::logic_error("wave history: a query before the oldest sample kept");
  const WaveSample& last = samples_.back();
  if (time >= last.time) {
    if (next && time < next->time) return slope(last, *next, time);
    return {time, 0.0, 0.0};
  }
  std::size_t k = samples_.size() - 1;
  while (samples_[k - 1].time > time) --k;
  return slope(samples_[k - 1], samples_[k], time);
}

std::vector<WavePiece> WaveHistory::pieces(double from, double to) const {
  std::vector<double> breaks{from};
  if (from < startTime_ && startTime_ < to) breaks.push_back(startTime_);
  for (const WaveSample& s : samples_)
    if (s.time > from && s.time < to && s.time != startTime_) breaks.push_back(s.time);
  breaks.push_back(to);
  std::vector<WavePiece> result;
  result.reserve(breaks.size() - 1);
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double begin = breaks[i], end = breaks[i + 1];
    // The only discontinuity is at the start: its left-hand value is the initial wave.
    const WaveSample last = end == startTime_ ? WaveSample{end, initial_.fromA, initial_.fromB} : at(end);
    result.push_back({begin, end, at(begin), last});
  }
  return result;
}

std::vector<double> WaveHistory::serialize() const {
  std::vector<double> v{startTime_, initial_.fromA, initial_.fromB};
  v.reserve(3 + 3 * samples_.size());
  for (const WaveSample& s : samples_) v.insert(v.end(), {s.time, s.fromA, s.fromB});
  return v;
}

WaveHistory WaveHistory::deserialize(std::span<const double> values) {
  if (values.size() < 3 || values.size() % 3 != 0)
    throw std::invalid_argument("wave history: " + std::to_string(values.size()) +
                                " numbers, expected 3 + 3 per sample");
  for (const double x : values)
    if (!std::isfinite(x)) throw std::invalid_argument("wave history: a number is not finite");
  WaveHistory h(values[0], values[1], values[2]);
  for (std::size_t i = 3; i < values.size(); i += 3) {
    const WaveSample s{values[i], values[i + 1], values[i + 2]};
    if (!h.samples_.empty() && !(s.time > h.samples_.back().time))
      throw std::invalid_argument("wave history: sample times do not increase");
    h.samples_.push_back(s);
  }
  return h;
}

}  // namespace gp::circuit
