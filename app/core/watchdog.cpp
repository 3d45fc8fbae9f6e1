#include "core/watchdog.h"

#include <unistd.h>

namespace sp {

Watchdog::Watchdog(int exit_code) : exit_code_(exit_code), thread_([this] { run(); }) {}

Watchdog::~Watchdog() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void Watchdog::arm(double seconds, std::string message) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        armed_ = true;
        deadline_ = std::chrono::steady_clock::now() +
                    std::chrono::microseconds(static_cast<long long>(seconds * 1e6));
        message_ = std::move(message) + "\n";
    }
    wake_.notify_all();
}

void Watchdog::setLastWords(std::function<void()> last_words) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_words_ = std::move(last_words);
}

void Watchdog::disarm() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        armed_ = false;
    }
    wake_.notify_all();
}

void Watchdog::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
        if (!armed_) {
            wake_.wait(lock);
            continue;
        }
        if (wake_.wait_until(lock, deadline_) == std::cv_status::timeout && armed_ && !stop_ &&
            std::chrono::steady_clock::now() >= deadline_) {
            // write(2) and _exit: the GL thread is stuck and may hold any lock, so no stdio, no destructors.
            const char* p = message_.data();
            size_t left = message_.size();
            while (left > 0) {
                ssize_t n = ::write(2, p, left);
                if (n <= 0) break;
                p += n;
                left -= size_t(n);
            }
            if (last_words_) last_words_();
            ::_exit(exit_code_);
        }
    }
}

}  // namespace sp
