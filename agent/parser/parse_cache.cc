#include "agent/parser/parse_cache.h"

namespace gda::parser {

std::shared_ptr<const ParsedUtterance> CompactParses(ParseResult& pr) {
  auto out = std::make_shared<ParsedUtterance>();
  out->pool = std::make_unique<semantics::TermPool>(&pr.pool().ontology());
  out->truncated = pr.truncated();
  size_t text = 0;
  for (const Parse& p : pr.parses()) {
    CachedParse c;
    c.category = pr.CategoryString(p);
    c.form = pr.FormString(p);
    c.score = p.score;
    c.term = out->pool->Import(pr.pool(), p.term);
    text += sizeof(CachedParse) + c.category.capacity() + c.form.capacity();
    out->parses.push_back(std::move(c));
  }
  out->bytes = sizeof(ParsedUtterance) + text + out->pool->LocalBytes();
  return out;
}

std::string ParseCache::Key(const std::vector<std::string>& tokens, int k) {
  // Each token after its length: no text a worker types can spell another's tokens.
  std::string key = std::to_string(k);
  for (const std::string& t : tokens) key.append(1, ' ').append(std::to_string(t.size())).append(1, ':').append(t);
  return key;
}

uint64_t ParseCache::Generation(const Lexicon& lexicon) {
  return lexicon.entries().size();  // entries are only ever added
}

void ParseCache::ClearIfStale(uint64_t generation) {
  if (generation == generation_) return;
  lru_.clear();
  index_.clear();
  bytes_ = 0;
  generation_ = generation;
}

std::shared_ptr<const ParsedUtterance> ParseCache::Find(const std::string& key, uint64_t generation) {
  std::lock_guard<std::mutex> lock(mu_);
  ClearIfStale(generation);
  auto it = index_.find(key);
  if (it == index_.end()) {
    ++misses_;
    return nullptr;
  }
  ++hits_;
  lru_.splice(lru_.begin(), lru_, it->second);
  return it->second->value;
}

void ParseCache::Insert(const std::string& key, std::shared_ptr<const ParsedUtterance> value, uint64_t generation) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!value || value->truncated || value->bytes > max_bytes_) return;
  ClearIfStale(generation);
  if (index_.count(key)) return;
  bytes_ += value->bytes + key.capacity();
  lru_.push_front({key, std::move(value)});
  index_[key] = lru_.begin();
  Evict();
}

void ParseCache::Resize(size_t max_bytes) {
  std::lock_guard<std::mutex> lock(mu_);
  max_bytes_ = max_bytes;
  Evict();
}

void ParseCache::Evict() {
  while (bytes_ > max_bytes_ && !lru_.empty()) {
    bytes_ -= lru_.back().value->bytes + lru_.back().key.capacity();
    index_.erase(lru_.back().key);
    lru_.pop_back();
  }
}

uint64_t ParseCache::hits() const {
  std::lock_guard<std::mutex> lock(mu_);
  return hits_;
}
uint64_t ParseCache::misses() const {
  std::lock_guard<std::mutex> lock(mu_);
  return misses_;
}
size_t ParseCache::bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return bytes_;
}
size_t ParseCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return lru_.size();
}

}  // namespace gda::parser
