#include "common/protocol/metrics.h"

#include "common/io/summary.h"

namespace skyweave {

msg::Metrics final_metrics(const std::string& run_id, const std::string& source,
                           const RejectCounter& rejects) {
  msg::Metrics m;
  m.run_id() = run_id;
  m.source() = source;
  m.kind(msg::MetricsKind::FINAL);
  for (const auto& [reason, n] : rejects.counts()) add_counter(m, "rejected." + reason, n);
  add_counter(m, "rss_kb", static_cast<std::uint64_t>(peak_rss_mb() * 1024.0));
  return m;
}

void add_counter(msg::Metrics& m, const std::string& name, std::uint64_t value) {
  msg::Counter c;
  c.name() = name;
  c.value(value);
  m.counters().push_back(c);
}

void add_sample(msg::Metrics& m, const std::string& name, std::vector<double> values) {
  msg::Sample s;
  s.name() = name;
  s.values(std::move(values));
  m.samples().push_back(std::move(s));
}

void add_traffic(msg::Metrics& m, const Traffic& traffic) {
  if (traffic.stepping_cpu_us) add_counter(m, "stepping_cpu_us", *traffic.stepping_cpu_us);
  for (int k = 0; k < kTopicCount; ++k) {
    const std::string topic = topic_name(static_cast<Topic>(k));
    const TopicFigures& f = traffic.topics[k];
    if (!f.hop_latency_us.empty()) {
      add_sample(m, std::string(kHopLatencyPrefix) + topic, f.hop_latency_us);
    }
    if (f.foreign_samples > 0) add_counter(m, "foreign." + topic, f.foreign_samples);
    if (f.messages_received > 0) {
      add_counter(m, "received." + topic + ".messages", f.messages_received);
      add_counter(m, "received." + topic + ".bytes", f.bytes_received);
    }
    if (f.messages_written == 0) continue;
    add_counter(m, "topic." + topic + ".messages", f.messages_written);
    add_counter(m, "topic." + topic + ".bytes", f.bytes_written);
  }
}

}  // namespace skyweave
