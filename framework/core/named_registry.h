#pragma once
// Entries by name, extendable at run time: the built-ins are added first, then whatever a
// program or a plug-in registers (explicitly, never from static initialisers, which a static
// library's linker silently drops). Registration must finish before planning starts: planner
// threads read entries without a lock. A deque keeps every returned reference valid as
// entries are added.

#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/core/input_error.h"

namespace bboe {

template <class Entry>
class NamedRegistry {
 public:
  // What an entry is, for messages: "planner", "edge-selection strategy".
  explicit NamedRegistry(std::string kind) : kind_(std::move(kind)) {}

  // Throws std::invalid_argument for an empty or already registered name.
  void add(Entry entry) {
    if (entry.name.empty()) throw std::invalid_argument("a " + kind_ + " needs a name");
    if (find(entry.name)) throw std::invalid_argument(kind_ + " registered twice: " + entry.name);
    entries_.push_back(std::move(entry));
  }
  const Entry* find(const std::string& name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  // Throws InputError(source, name, ...) listing the known names; source is where the name
  // came from ("--planner", "strategy").
  const Entry& require(const std::string& name, const std::string& source) const {
    if (const Entry* e = find(name)) return *e;
    std::string known;
    for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
    throw InputError(source, name, "unknown " + kind_ + " (known: " + known + ")");
  }
  const std::deque<Entry>& entries() const { return entries_; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

 private:
  std::string kind_;
  std::deque<Entry> entries_;
};

}  // namespace bboe
