#pragma once
// CURVE key pairs of lectures (Z85 text, 40 characters each), key files, and the join
// line a teacher hands out: "tcp://HOST:PORT?key=<presenter public key>[&secret=<key>]",
// its keys as 64 hex digits (shell- and URL-safe, unlike Z85).

#include <optional>
#include <string>

namespace nb::viewer {

struct CurveKeyPair {
    std::string publicKey;  // Z85, 40 characters
    std::string secretKey;  // Z85, 40 characters
};

// A fresh key pair (libsodium's random source through libzmq).
CurveKeyPair generateCurveKeyPair();
// The public key of a secret key; nothing when `secretKey` is not a Z85 CURVE key.
std::optional<std::string> curvePublicKeyOf(const std::string& secretKey);
bool isCurveKey(const std::string& z85);

// Key files: "public <key>\nsecret <key>\n" (Z85), written with mode 0600.
std::string hexOfCurveKey(const std::string& z85);
// 64 hex digits -> Z85; "" when `hex` is not a key's 64 hex digits.
std::string curveKeyOfHex(const std::string& hex);
bool writeKeyFile(const std::string& path, const CurveKeyPair& keys, std::string* error);
std::optional<CurveKeyPair> readKeyFile(const std::string& path, std::string* error);

// What `nubuck --join` is given.
struct JoinAddress {
    std::string endpoint;   // tcp://HOST:PORT (updates; snapshots on PORT + 1)
    std::string serverKey;  // the presenter's (or relay's) public key
    std::string secret;     // the lecture secret (a shared client secret key), may be empty
};
std::optional<JoinAddress> parseJoinAddress(const std::string& text, std::string* error);
std::string formatJoinAddress(const JoinAddress& address);
// tcp://HOST:PORT -> tcp://HOST:PORT+1 (the snapshot endpoint); nothing for other forms.
std::optional<std::string> snapshotEndpointOf(const std::string& endpoint);

}  // namespace nb::viewer
