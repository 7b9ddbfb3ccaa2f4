/// \file
/// nb::ConnectOptions: where and how a session reaches a viewer.
/// \ingroup session
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nb/error.h"
#include "nb/result.h"

namespace nb {

/// \addtogroup session
/// @{

/// The endpoint a viewer listens on by default (loopback only).
inline constexpr const char* kDefaultEndpoint = "tcp://127.0.0.1:47800";

/// Client: an ordinary algorithm. OperatorHost: the viewer's built-in operator host
/// (its entities are not marked as a disconnected client's when it exits).
enum class ClientRole : std::uint8_t { Client, OperatorHost };

/// Where and how a session reaches a viewer; every field has a default that suits a local
/// viewer. A plain value passed to Session::connect / Session::tryConnect.
struct ConnectOptions {
    /// ZeroMQ endpoint ("tcp://host:port", "ipc:///path"). Empty: the `NUBUCK_VIEWER`
    /// environment variable, else `kDefaultEndpoint`.
    std::string endpoint{};
    /// Shown by the viewer; also orders entities in the world hash.
    std::string clientName = "nubuck-client";
    /// Client for algorithms; OperatorHost only for the viewer's own operator host.
    ClientRole role = ClientRole::Client;

    /// How long `connect` waits for the viewer's Welcome.
    std::chrono::milliseconds connectTimeout{5000};
    /// How long a query (`trySnapshot`, `trySync`, ...) waits for its reply.
    std::chrono::milliseconds requestTimeout{10000};
    /// false: `connect` returns at once; the session connects in the background and sends
    /// its state when a viewer answers.
    bool waitForViewer = true;
    /// After losing the viewer, keep trying and re-send all state when one answers.
    bool reconnect = true;

    /// When no viewer answers within `connectTimeout`, start one: the binary named by
    /// `viewerBinary`, else `NUBUCK_VIEWER_BINARY`, else `nubuck` on PATH, run as
    /// `<binary> --listen <endpoint> <viewerArguments...>`; then wait `spawnTimeout`.
    bool spawnViewer = false;
    /// The viewer binary to start; empty: `NUBUCK_VIEWER_BINARY`, else `nubuck` on PATH.
    std::string viewerBinary{};
    /// Extra arguments for a started viewer (e.g. "--headless").
    std::vector<std::string> viewerArguments{};
    /// How long a started viewer may take to answer.
    std::chrono::milliseconds spawnTimeout{20000};

    /// Liveness (PROTOCOL.md): a heartbeat after this long without sending, and the
    /// viewer counts as gone after `heartbeatTimeout` of silence.
    std::chrono::milliseconds heartbeatInterval{1000};
    /// Silence after which the viewer counts as gone.
    std::chrono::milliseconds heartbeatTimeout{3000};

    /// Non-empty: every message the session sends is also written to this file, with its
    /// time, for `Session::tryReplay` / `nubuck-replay` (nb/recording.h). Empty: the file
    /// named by the `NUBUCK_RECORD` environment variable (when `recordFromEnvironment`),
    /// which only the first session of a process that reads it takes; later sessions do
    /// not record, and a viewer the session starts (`spawnViewer`) does not see the
    /// variable. The environment is never changed.
    std::string recordPath{};
    /// false: ignore `NUBUCK_RECORD` (e.g. a program that replays recordings); an explicit
    /// `recordPath` still records.
    bool recordFromEnvironment = true;

    /// The viewer's access token, for a viewer started with `--token` (a classroom on a
    /// shared network). Empty: the `NUBUCK_TOKEN` environment variable, else none.
    std::string accessToken{};

    /// The viewer's public key, for a viewer listening beyond loopback (which encrypts its
    /// client endpoint with CURVE and logs the key at start): 64 hex digits or 40 Z85
    /// characters. Empty: the `NUBUCK_VIEWER_KEY` environment variable, else none
    /// (plaintext, as loopback viewers expect).
    std::string viewerKey{};

    /// Receives the errors of the plain (non-`try`) calls and errors the viewer reports
    /// (the one error policy: nb::Session, "Errors"). Called on the user's thread (inside
    /// the failing call or inside `processEvents`). Empty: print to stderr.
    /// `nb::throwError`: throw nb::Exception.
    std::function<void(const Error&)> errorHandler{};
};

/// The endpoint `options` resolves to (explicit, `NUBUCK_VIEWER`, default).
std::string resolveEndpoint(const ConnectOptions& options);

/// The access token `options` resolves to (explicit, `NUBUCK_TOKEN`, none).
std::string resolveAccessToken(const ConnectOptions& options);

/// The viewer key `options` resolves to (explicit, `NUBUCK_VIEWER_KEY`, none) as 40 Z85
/// characters; empty when none is given or it is neither 64 hex digits nor Z85.
std::string resolveViewerKey(const ConnectOptions& options);

/// The viewer binary `options` resolves to (explicit, `NUBUCK_VIEWER_BINARY`, PATH),
/// or an error naming what was tried.
Result<std::string> resolveViewerBinary(const ConnectOptions& options);

/// @}

}  // namespace nb
