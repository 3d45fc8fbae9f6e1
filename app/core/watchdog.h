// A deadline for work that may never return: a draw call running a shader
// that loops forever blocks inside the GL driver, where no exception or flag
// can reach it. When the armed deadline passes, the watchdog's thread prints
// the message and ends the process with `exit_code`, the one way out that
// works whatever the driver is doing.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace sp {

class Watchdog {
public:
    explicit Watchdog(int exit_code);
    ~Watchdog();
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    // From now, `seconds` until the process ends with `message` on stderr.
    void arm(double seconds, std::string message);
    void disarm();
    // Run on the watchdog's thread after the message, before the process ends: a batch writes its
    // report there. It must not wait on anything the stuck thread may hold.
    void setLastWords(std::function<void()> last_words);

private:
    void run();

    int exit_code_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool armed_ = false, stop_ = false;
    std::chrono::steady_clock::time_point deadline_;
    std::string message_;
    std::function<void()> last_words_;
    std::thread thread_;
};

}  // namespace sp
