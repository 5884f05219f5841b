// The journal of crash survival (common/io/journal.h) per record: CRC-32 alone, and a whole
// append (the checksum, the copy into the mapped window, a new window every 1 MiB), for records
// of the sizes a swarm journals: a report or an action (~100 bytes), a slot's metrics rows
// (~1 kB) and a BO-MADDPG policy (~50 kB); and a received sample encoded again as the record's
// payload (common/transport/dds/message_codec.h): an observation, and a policy of N floats.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include "common/io/journal.h"
#include "common/transport/dds/message_codec.h"

namespace skyweave {
namespace {

std::string payload_of(std::size_t size) {
  std::string bytes(size, '\0');
  for (std::size_t k = 0; k < size; ++k) bytes[k] = static_cast<char>(k * 131 + 7);
  return bytes;
}

void BM_Crc32(benchmark::State& state) {
  const std::string bytes = payload_of(static_cast<std::size_t>(state.range(0)));
  std::uint32_t crc = 0;
  for (auto _ : state) {
    crc = crc32(bytes, crc);
    benchmark::DoNotOptimize(crc);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

void BM_JournalAppend(benchmark::State& state) {
  const std::string bytes = payload_of(static_cast<std::size_t>(state.range(0)));
  const auto file = std::filesystem::temp_directory_path() /
                    ("skyweave-journal-bench-" + std::to_string(::getpid()));
  std::filesystem::remove(file);
  // The file starts over every 64 MiB (untimed): the benchmark does not fill the disk.
  constexpr std::uint64_t kRestartAt = 64 << 20;
  std::optional<JournalWriter> writer(std::in_place, file);
  for (auto _ : state) {
    writer->append(2, bytes);
    if (writer->bytes_written() > kRestartAt) {
      state.PauseTiming();
      writer.reset();
      std::filesystem::remove(file);
      writer.emplace(file);
      state.ResumeTiming();
    }
  }
  writer.reset();
  std::filesystem::remove(file);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

void BM_EncodeObservation(benchmark::State& state) {
  const dds::MessageCodec codec;
  msg::Observation o;
  o.run_id() = "swarm-20261225-071234-5f3a";
  o.uav(3);
  o.features().assign(15, 0.25F);
  const Message m(o);
  std::string bytes;
  for (auto _ : state) {
    codec.encode(m, bytes);
    benchmark::DoNotOptimize(bytes.data());
  }
}

void BM_EncodePolicy(benchmark::State& state) {
  const dds::MessageCodec codec;
  msg::Policy p;
  p.run_id() = "swarm-20261225-071234-5f3a";
  p.actor().assign(static_cast<std::size_t>(state.range(0)), 0.5F);
  const Message m(p);
  std::string bytes;
  for (auto _ : state) {
    codec.encode(m, bytes);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0) * 4);
}

BENCHMARK(BM_Crc32)->Arg(100)->Arg(1000)->Arg(4000)->Arg(50000);
BENCHMARK(BM_JournalAppend)->Arg(100)->Arg(1000)->Arg(4000)->Arg(50000);
BENCHMARK(BM_EncodeObservation);
BENCHMARK(BM_EncodePolicy)->Arg(12500);

}  // namespace
}  // namespace skyweave

BENCHMARK_MAIN();
