#include "viewer/core/lecture_keys.h"

#include <zmq.h>

#include <fstream>
#include <sstream>

#include <sys/stat.h>

namespace nb::viewer {

CurveKeyPair generateCurveKeyPair() {
    char pub[41] = {}, sec[41] = {};
    zmq_curve_keypair(pub, sec);
    return {pub, sec};
}

bool isCurveKey(const std::string& z85) {
    if (z85.size() != 40)
        return false;
    unsigned char bytes[32];
    return zmq_z85_decode(bytes, z85.c_str()) != nullptr;
}

std::optional<std::string> curvePublicKeyOf(const std::string& secretKey) {
    if (!isCurveKey(secretKey))
        return std::nullopt;
    char pub[41] = {};
    if (zmq_curve_public(pub, secretKey.c_str()) != 0)
        return std::nullopt;
    return std::string(pub);
}

bool writeKeyFile(const std::string& path, const CurveKeyPair& keys, std::string* error) {
    const mode_t old = ::umask(077);
    std::ofstream out(path, std::ios::trunc);
    ::umask(old);
    if (!out) {
        *error = "cannot write " + path;
        return false;
    }
    out << "# Nubuck CURVE key pair: keep the secret line private\n"
        << "public " << keys.publicKey << "\nsecret " << keys.secretKey << "\n";
    out.close();
    ::chmod(path.c_str(), 0600);
    if (!out) {
        *error = "cannot write " + path;
        return false;
    }
    return true;
}

std::optional<CurveKeyPair> readKeyFile(const std::string& path, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = "cannot read the key file " + path;
        return std::nullopt;
    }
    CurveKeyPair keys;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string name, value;
        words >> name >> value;
        if (name == "public")
            keys.publicKey = value;
        else if (name == "secret")
            keys.secretKey = value;
    }
    if (!isCurveKey(keys.secretKey)) {
        *error = path + " holds no CURVE secret key (make one with nubuck --gen-key FILE)";
        return std::nullopt;
    }
    const auto derived = curvePublicKeyOf(keys.secretKey);
    if (!keys.publicKey.empty() && derived != keys.publicKey) {
        *error = path + ": the public key does not belong to the secret key";
        return std::nullopt;
    }
    keys.publicKey = *derived;
    return keys;
}

namespace {

// Keys travel in join lines as 64 hex digits: Z85 uses '?', '&', '=' and '#', which
// would break the line apart and need quoting in a shell.
std::string hexOfZ85(const std::string& z85) {
    unsigned char bytes[32];
    if (z85.size() != 40 || zmq_z85_decode(bytes, z85.c_str()) == nullptr)
        return "";
    static const char digits[] = "0123456789abcdef";
    std::string hex;
    for (unsigned char b : bytes) {
        hex += digits[b >> 4];
        hex += digits[b & 15];
    }
    return hex;
}

std::string z85OfHex(const std::string& hex) {
    if (hex.size() != 64 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
        return "";
    unsigned char bytes[32];
    for (int i = 0; i < 32; ++i)
        bytes[i] = static_cast<unsigned char>(std::stoi(hex.substr(2 * i, 2), nullptr, 16));
    char z85[41] = {};
    zmq_z85_encode(z85, bytes, 32);
    return z85;
}

}  // namespace

std::string hexOfCurveKey(const std::string& z85) {
    return hexOfZ85(z85);
}

std::string curveKeyOfHex(const std::string& hex) {
    return z85OfHex(hex);
}

std::optional<JoinAddress> parseJoinAddress(const std::string& text, std::string* error) {
    JoinAddress address;
    const std::size_t q = text.find('?');
    address.endpoint = text.substr(0, q);
    if (address.endpoint.rfind("tcp://", 0) != 0 ||
        address.endpoint.find(':', 6) == std::string::npos) {
        *error = "a lecture address is tcp://HOST:PORT?key=<presenter key>, not '" + text + "'";
        return std::nullopt;
    }
    if (q != std::string::npos) {
        std::istringstream params(text.substr(q + 1));
        std::string param;
        while (std::getline(params, param, '&')) {
            const std::size_t eq = param.find('=');
            const std::string name = param.substr(0, eq);
            const std::string value = eq == std::string::npos ? "" : param.substr(eq + 1);
            if (name == "key") {
                address.serverKey = z85OfHex(value);
                if (address.serverKey.empty()) {
                    *error = "the presenter key in the lecture address is not 64 hex digits";
                    return std::nullopt;
                }
            } else if (name == "secret") {
                address.secret = z85OfHex(value);
                if (address.secret.empty()) {
                    *error = "the lecture secret in the address is not 64 hex digits";
                    return std::nullopt;
                }
            } else {
                *error = "unknown part '" + name + "' in the lecture address";
                return std::nullopt;
            }
        }
    }
    if (!snapshotEndpointOf(address.endpoint)) {
        *error = "the lecture address needs a numeric port: " + address.endpoint;
        return std::nullopt;
    }
    return address;
}

std::string formatJoinAddress(const JoinAddress& address) {
    std::string text = address.endpoint + "?key=" + hexOfZ85(address.serverKey);
    if (!address.secret.empty())
        text += "&secret=" + hexOfZ85(address.secret);
    return text;
}

std::optional<std::string> snapshotEndpointOf(const std::string& endpoint) {
    const std::size_t colon = endpoint.rfind(':');
    if (endpoint.rfind("tcp://", 0) != 0 || colon == std::string::npos || colon < 6)
        return std::nullopt;
    const std::string port = endpoint.substr(colon + 1);
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    const int p = std::stoi(port);
    if (p <= 0 || p >= 65535)
        return std::nullopt;
    return endpoint.substr(0, colon + 1) + std::to_string(p + 1);
}

}  // namespace nb::viewer
