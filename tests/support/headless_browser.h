// A real headless Chromium for tests and the benchmark, driven over the DevTools protocol
// (one WebSocket to the browser, one session per page): open pages, evaluate JavaScript
// in them, take screenshots. Needs Debian's `chromium` and a QCoreApplication-capable
// process (one is made when there is none).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nb::testsupport {

class HeadlessBrowser {
public:
    /// Starts Chromium with its profile in `workDir`; ok() says whether it came up.
    /// `extraArguments` are added to its command line (e.g. --ignore-certificate-errors).
    explicit HeadlessBrowser(const std::string& workDir,
                             const std::vector<std::string>& extraArguments = {});
    ~HeadlessBrowser();
    HeadlessBrowser(const HeadlessBrowser&) = delete;
    HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;

    bool ok() const;
    /// Why it is not ok (or the last command's failure).
    std::string error() const;

    /// Opens `url` in a new window of `width` x `height` CSS pixels; its page number, or
    /// nothing when the browser refused.
    std::optional<int> open(const std::string& url, int width, int height);
    /// The JSON of `expression`'s value in page `page` (promises awaited); nothing when it
    /// threw or the page is gone.
    std::optional<std::string> evaluate(int page, const std::string& expression);
    /// Polls `expression` every 50 ms until it is `true` or `limit` passes.
    bool waitFor(int page, const std::string& expression,
                 std::chrono::milliseconds limit = std::chrono::seconds(30));
    /// The page as PNG bytes.
    std::optional<std::vector<unsigned char>> screenshot(int page);

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::testsupport
