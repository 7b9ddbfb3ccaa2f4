#pragma once
// The raw-ZeroMQ baselines: the same transport (ipc) between two processes, with the
// socket types Nubuck uses (the peer that stands for the viewer binds a ROUTER, the one
// that stands for the client connects a DEALER), but no encoding, validation or world.
// The helper side runs in a child process: this program started again with `--helper`.

#include <cstddef>
#include <string>
#include <vector>

namespace nb::bench {

// Helper modes (entered through `nubuck-bench --helper <mode> --endpoint <e>`).
// "raw-sink": binds a ROUTER, swallows frames, answers each one-byte 'S' frame with 'A';
// quits on 'Q'.
int runRawSink(const std::string& endpoint);
// "raw-echo": connects a DEALER to a ROUTER at `endpoint`, says hello, and echoes every
// frame back until it gets 'Q'.
int runRawEcho(const std::string& endpoint);

// Seconds to move `totalBytes` in frames of at most `chunkBytes` from this process to a
// raw sink child (started from `selfBinary`), up to the sink's acknowledgement; one value
// per repeat.
std::vector<double> measureRawTransferSecs(const std::string& selfBinary,
                                           const std::string& endpoint, std::size_t totalBytes,
                                           std::size_t chunkBytes, int repeats, std::string& error);

// Seconds of one raw ping-pong of `frameBytes` with an echo child, one value per round.
std::vector<double> measureRawPingPongSecs(const std::string& selfBinary,
                                           const std::string& endpoint, std::size_t frameBytes,
                                           int rounds, std::string& error);

}  // namespace nb::bench
