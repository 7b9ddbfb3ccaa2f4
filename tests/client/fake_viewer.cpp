// A stand-in `nubuck` binary for the spawn test: a TestPeer listening where it is told.
//     nbclient_fake_viewer --listen <endpoint> [--exit-on-goodbye]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "test_peer.h"

int main(int argc, char** argv) {
    std::string endpoint;
    bool exitOnGoodbye = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--listen") == 0 && i + 1 < argc)
            endpoint = argv[++i];
        if (std::strcmp(argv[i], "--exit-on-goodbye") == 0)
            exitOnGoodbye = true;
    }
    if (endpoint.empty()) {
        std::fprintf(stderr, "usage: %s --listen <endpoint> [--exit-on-goodbye]\n", argv[0]);
        return 2;
    }
    nb::test::TestPeer peer({endpoint, 1, true, 1});
    // Never outlive a test run by much.
    peer.waitUntil(
        [&](const nb::test::TestPeer::State& s) { return exitOnGoodbye && s.goodbyes > 0; },
        std::chrono::seconds(30));
    return 0;
}
