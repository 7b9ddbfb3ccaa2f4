// A real nb::Session for integration tests, connected or thrown: the test fails loudly
// when the viewer it started does not answer.
#pragma once

#include <stdexcept>
#include <string>

#include "nb/nb.h"

namespace nb::testsupport {

inline Session connectTo(const std::string& endpoint, const std::string& name,
                         const std::string& recordPath = {}) {
    ConnectOptions options;
    options.endpoint = endpoint;
    options.clientName = name;
    options.recordPath = recordPath;
    Result<Session> session = Session::tryConnect(options);
    if (!session)
        throw std::runtime_error(session.error().message);
    return std::move(session).value();
}

}  // namespace nb::testsupport
