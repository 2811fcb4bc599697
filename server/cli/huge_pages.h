// Transparent huge pages for a batch command's heap. Where page faults are
// dear (a virtual machine: ~9 us per 4 KiB page here), a retrain shard spent
// a quarter of its CPU faulting in the ~70 MB it touches once; 2 MiB pages
// take 16k faults down to 3k for ~25 % more RSS. Not for `gda serve`, whose
// resident memory per session is a figure of its own.
#ifndef GDA_SERVER_CLI_HUGE_PAGES_H_
#define GDA_SERVER_CLI_HUGE_PAGES_H_

namespace gda::cli {

// From now on, memory jemalloc maps for the process is advised as huge-page
// backed (madvise MADV_HUGEPAGE), as its opt.thp "always" would do from the
// start. Returns false, changing nothing, when gda does not link jemalloc
// (sanitizer builds) or the allocator refuses; the process runs as before.
// Call once, early, before other threads start.
bool AdviseHugePages();

}  // namespace gda::cli

#endif  // GDA_SERVER_CLI_HUGE_PAGES_H_
