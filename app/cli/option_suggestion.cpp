#include "cli/option_suggestion.h"

#include <algorithm>

namespace sp {

int editDistance(const std::string& a, const std::string& b) {
    if (a.size() > 64 || b.size() > 64) return 1000;
    std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = int(j);
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = int(i);
        for (size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string nearestOption(const std::string& typed, const std::vector<std::string>& known) {
    std::string best;
    int best_d = 1 << 30;
    for (const std::string& k : known) {
        const int d = editDistance(typed, k);
        if (d < best_d) {
            best_d = d;
            best = k;
        }
    }
    const int allowed = std::max(1, int(typed.size()) / 3);
    if (!best.empty() && best_d <= allowed) return best;
    std::string prefixed;
    for (const std::string& k : known)
        if (typed.size() >= 3 && k.rfind(typed, 0) == 0) {
            if (!prefixed.empty()) return "";
            prefixed = k;
        }
    return prefixed;
}

}  // namespace sp
