#include "server/cli/huge_pages.h"

#ifdef GDA_JEMALLOC
#include <jemalloc/jemalloc.h>
#include <sys/mman.h>

#include <cstdlib>
#include <string>
#endif

namespace gda::cli {

#ifdef GDA_JEMALLOC
namespace {

extent_hooks_t* default_hooks = nullptr;
extent_hooks_t huge_hooks;

// jemalloc's own allocation, then the advice. No malloc here: jemalloc calls it mid-allocation.
void* AllocHuge(extent_hooks_t*, void* new_addr, size_t size, size_t alignment, bool* zero, bool* commit,
                unsigned arena_ind) {
  void* p = default_hooks->alloc(default_hooks, new_addr, size, alignment, zero, commit, arena_ind);
  if (p) madvise(p, size, MADV_HUGEPAGE);  // advice: a refusal leaves 4 KiB pages
  return p;
}

}  // namespace

bool AdviseHugePages() {
  if (default_hooks) return true;
  // Allocations from opt.oversize_threshold (8 MiB) up go to an arena of their own,
  // made on the first of them with jemalloc's hooks; make it now, to give it ours.
  size_t oversize = 0;
  size_t size = sizeof(oversize);
  if (mallctl("opt.oversize_threshold", &oversize, &size, nullptr, 0) == 0 && oversize > 0)
    free(mallocx(oversize, 0));
  unsigned narenas = 0;
  size = sizeof(narenas);
  if (mallctl("arenas.narenas", &narenas, &size, nullptr, 0) != 0 || narenas == 0) return false;
  extent_hooks_t* hooks = nullptr;
  size = sizeof(hooks);
  if (mallctl("arena.0.extent_hooks", &hooks, &size, nullptr, 0) != 0 || !hooks || !hooks->alloc) return false;
  default_hooks = hooks;
  huge_hooks = *hooks;  // every other hook stays jemalloc's
  huge_hooks.alloc = AllocHuge;
  extent_hooks_t* mine = &huge_hooks;
  bool all = true;
  // Arenas not yet used are created with the hooks (threads pick theirs later).
  for (unsigned i = 0; i < narenas; ++i) {
    const std::string name = "arena." + std::to_string(i) + ".extent_hooks";
    all = mallctl(name.c_str(), nullptr, nullptr, &mine, sizeof(mine)) == 0 && all;
  }
  return all;
}

#else

bool AdviseHugePages() { return false; }

#endif

}  // namespace gda::cli
