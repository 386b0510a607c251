#pragma once
// `gpmppi bench dds`: one-way latency (p50/p99) and throughput for payloads of 4 KiB … 4 MiB over
// (a) in-process zero-copy, (b) cross-process data-sharing with loans, (c) the shared-memory
// transport (serialized copies), (d) UDP on loopback.

#include <string>

namespace gpmppi::tools {

struct BenchDdsOptions {
  int samples = 300;   ///< latency samples per payload and path
  int domain = 190;    ///< DDS domain for the benchmark's own participants
  std::string output;  ///< markdown file for the table (optional)
  std::string role;    ///< internal: "reader,<path>,<bytes>" in the child process
};

int bench_dds(const BenchDdsOptions& options);

}  // namespace gpmppi::tools
