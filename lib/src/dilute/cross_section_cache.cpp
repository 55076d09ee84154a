#include <ktc/dilute/cross_section_cache.hpp>

#include <algorithm>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>

namespace ktc {

namespace {

/// Everything a table depends on, as text (exact numbers: format_value round-trips).
std::string request_key(const std::string& identity, double E_min, double E_max, int lmax, const CrossSectionTableOptions& o) {
  std::vector<int> ctrl = o.controlled;
  std::sort(ctrl.begin(), ctrl.end());
  ctrl.erase(std::unique(ctrl.begin(), ctrl.end()), ctrl.end());
  std::string k = identity + "|E=" + format_value(E_min) + "," + format_value(E_max) + "|l=" + std::to_string(lmax) +
                  "|tol=" + format_value(o.rel_tol) + "|panels=" + std::to_string(o.max_panels) + "|q=" +
                  format_value(o.cross_section.rel_tol) + "," + std::to_string(o.cross_section.max_intervals) + "," +
                  std::to_string(o.cross_section.max_chi_intervals) + "|ctrl=";
  for (int l : ctrl) k += std::to_string(l) + ",";
  return k;
}

/// The store: most recently used first.
class Cache {
 public:
  static Cache& instance() {
    static Cache c;
    return c;
  }

  std::shared_ptr<const CrossSectionTable> find(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = index_.find(key);
    if (it == index_.end()) return ++stats_.misses, nullptr;
    ++stats_.hits;
    entries_.splice(entries_.begin(), entries_, it->second);  // now the most recent
    return it->second->second;
  }

  void insert(const std::string& key, std::shared_ptr<const CrossSectionTable> table) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index_.count(key) || table->bytes() > stats_.capacity) return;
    entries_.emplace_front(key, std::move(table));
    index_[key] = entries_.begin();
    stats_.bytes += entries_.front().second->bytes();
    evict();
  }

  CrossSectionCacheStats stats() {
    std::lock_guard<std::mutex> lock(mutex_);
    CrossSectionCacheStats s = stats_;
    s.tables = entries_.size();
    return s;
  }

  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear(), index_.clear();
    const std::size_t capacity = stats_.capacity;
    stats_ = {};
    stats_.capacity = capacity;
  }

  void set_capacity(std::size_t bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.capacity = bytes;
    evict();
  }

 private:
  void evict() {  // called with the lock held
    while (stats_.bytes > stats_.capacity && !entries_.empty()) {
      stats_.bytes -= entries_.back().second->bytes();
      index_.erase(entries_.back().first);
      entries_.pop_back();
    }
  }

  using Entry = std::pair<std::string, std::shared_ptr<const CrossSectionTable>>;
  std::mutex mutex_;
  std::list<Entry> entries_;
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  CrossSectionCacheStats stats_;
};

}  // namespace

CrossSectionCacheStats cross_section_cache_stats() { return Cache::instance().stats(); }
void clear_cross_section_cache() { Cache::instance().clear(); }
void set_cross_section_cache_capacity(std::size_t bytes) { Cache::instance().set_capacity(bytes); }

std::shared_ptr<const CrossSectionTable> cached_cross_section_table(const Potential& p, double E_min, double E_max, int lmax,
                                                                  const CrossSectionTableOptions& opt, bool* built) {
  const std::string identity = p.identity();
  const std::string key = identity.empty() ? std::string() : request_key(identity, E_min, E_max, lmax, opt);
  if (!key.empty())
    if (auto hit = Cache::instance().find(key)) {
      if (built) *built = false;
      return hit;
    }
  auto table = std::make_shared<const CrossSectionTable>(p, E_min, E_max, lmax, opt);
  if (built) *built = true;
  if (!key.empty() && table->status() == Status::ok) Cache::instance().insert(key, table);
  return table;
}

}  // namespace ktc
