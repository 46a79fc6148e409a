#include "flight/operator/remote_replay.hpp"

#include <fmt/format.h>

#include "io/errors.hpp"

namespace momav::flight {

ReplayRadio::ReplayRadio(std::vector<std::uint8_t> bytes, const RemoteConfig& c, const std::string& source)
    : bytes_(std::move(bytes)), period_(c.frame_period_s), stream_(c) {
  // Where each channel frame ends: the same decoder, one byte at a time.
  hw::RadioStreamDecoder probe(c.protocol);
  for (std::size_t i = 0; i < bytes_.size(); ++i)
    if (probe.push(&bytes_[i], 1) > 0) frame_end_.push_back(i + 1);
  if (frame_end_.empty())
    throw InputError(source, "", fmt::format("no {} channel frame in {} bytes (the remote file's protocol is {})",
                                             hw::to_string(c.protocol), bytes_.size(), hw::to_string(c.protocol)));
}

void ReplayRadio::poll(double now, RemoteInput& in) {
  while (next_ < frames() && double(next_) * period_ <= now + 1e-9) {
    const std::size_t end = frame_end_[std::size_t(next_)];
    stream_.push(double(next_) * period_, in, bytes_.data() + fed_, end - fed_);
    fed_ = end;
    ++next_;
  }
}

}  // namespace momav::flight
