#include "server/store/wal_write_buffer.h"

#include <sqlite3.h>

#include <new>
#include <string>

namespace gda::store {
namespace {

// Bytes gathered before they go out regardless (a batch of many turns). The
// unix VFS writes at most 128 KiB - 1 in one call (it never expects more than
// a 64 KiB page): a full buffer plus a page must stay under that.
constexpr size_t kMaxGathered = size_t{64} << 10;
// A WAL frame's header; bytes 4-7 hold the database size after the commit on
// a commit frame and 0 on any other. Pages are at least 512 bytes, and the log's
// own header 32, so a 24-byte write is always a frame header.
constexpr int kFrameHeaderBytes = 24;

struct WalFile {
  sqlite3_file base;              // its methods are kWalMethods
  sqlite3_file* real = nullptr;   // the default VFS's file, in the same allocation after this one
  std::string gathered;           // consecutive bytes not yet written
  sqlite3_int64 gathered_at = 0;  // where they go in the file
  bool commit_page_next = false;  // the last write was a commit frame's header
};

// The default VFS's file goes after ours, aligned as SQLite aligns its allocations.
constexpr int kRealOffset = (sizeof(WalFile) + 15) / 16 * 16;

sqlite3_vfs* real_vfs = nullptr;
sqlite3_vfs wal_vfs;

WalFile* Of(sqlite3_file* f) { return reinterpret_cast<WalFile*>(f); }
sqlite3_file* Real(sqlite3_file* f) { return Of(f)->real; }

int Flush(WalFile* f) {
  if (f->gathered.empty()) return SQLITE_OK;
  int rc = f->real->pMethods->xWrite(f->real, f->gathered.data(), static_cast<int>(f->gathered.size()), f->gathered_at);
  f->gathered.clear();
  return rc;
}
int Flush(sqlite3_file* f) { return Flush(Of(f)); }

int Write(sqlite3_file* file, const void* data, int n, sqlite3_int64 at) {
  WalFile* f = Of(file);
  const bool follows = at == f->gathered_at + static_cast<sqlite3_int64>(f->gathered.size());
  if (!f->gathered.empty() && (!follows || f->gathered.size() + n > kMaxGathered)) {
    if (int rc = Flush(f); rc != SQLITE_OK) return rc;
  }
  try {
    if (f->gathered.empty()) f->gathered_at = at;
    f->gathered.append(static_cast<const char*>(data), static_cast<size_t>(n));
  } catch (const std::bad_alloc&) {
    f->gathered.clear();
    return SQLITE_IOERR_NOMEM;
  }
  if (n == kFrameHeaderBytes) {
    const auto* h = static_cast<const unsigned char*>(data);
    f->commit_page_next = (h[4] | h[5] | h[6] | h[7]) != 0;
    return SQLITE_OK;
  }
  // The commit frame's page: the transaction is in the file before SQLite
  // publishes it, and a failed write fails the commit as it always did.
  if (f->commit_page_next) {
    f->commit_page_next = false;
    return Flush(f);
  }
  return SQLITE_OK;
}

int Close(sqlite3_file* file) {
  WalFile* f = Of(file);
  int rc = Flush(f);
  int closed = f->real->pMethods->xClose(f->real);
  f->~WalFile();
  return rc != SQLITE_OK ? rc : closed;
}

// Everything that reads, measures, syncs or cuts the log sees it whole.
int Read(sqlite3_file* f, void* out, int n, sqlite3_int64 at) {
  int rc = Flush(f);
  return rc != SQLITE_OK ? rc : Real(f)->pMethods->xRead(Real(f), out, n, at);
}
int Truncate(sqlite3_file* f, sqlite3_int64 size) {
  int rc = Flush(f);
  return rc != SQLITE_OK ? rc : Real(f)->pMethods->xTruncate(Real(f), size);
}
int Sync(sqlite3_file* f, int flags) {
  int rc = Flush(f);
  return rc != SQLITE_OK ? rc : Real(f)->pMethods->xSync(Real(f), flags);
}
int FileSize(sqlite3_file* f, sqlite3_int64* size) {
  int rc = Flush(f);
  return rc != SQLITE_OK ? rc : Real(f)->pMethods->xFileSize(Real(f), size);
}
int FileControl(sqlite3_file* f, int op, void* arg) {
  int rc = Flush(f);
  return rc != SQLITE_OK ? rc : Real(f)->pMethods->xFileControl(Real(f), op, arg);
}

// The rest as the default VFS does it (the log is never locked, mapped or shared).
int Lock(sqlite3_file* f, int level) { return Real(f)->pMethods->xLock(Real(f), level); }
int Unlock(sqlite3_file* f, int level) { return Real(f)->pMethods->xUnlock(Real(f), level); }
int CheckReservedLock(sqlite3_file* f, int* out) { return Real(f)->pMethods->xCheckReservedLock(Real(f), out); }
int SectorSize(sqlite3_file* f) { return Real(f)->pMethods->xSectorSize(Real(f)); }
int DeviceCharacteristics(sqlite3_file* f) { return Real(f)->pMethods->xDeviceCharacteristics(Real(f)); }
int ShmMap(sqlite3_file* f, int region, int size, int extend, void volatile** out) {
  return Real(f)->pMethods->xShmMap(Real(f), region, size, extend, out);
}
int ShmLock(sqlite3_file* f, int offset, int n, int flags) {
  return Real(f)->pMethods->xShmLock(Real(f), offset, n, flags);
}
void ShmBarrier(sqlite3_file* f) { Real(f)->pMethods->xShmBarrier(Real(f)); }
int ShmUnmap(sqlite3_file* f, int del) { return Real(f)->pMethods->xShmUnmap(Real(f), del); }
int Fetch(sqlite3_file* f, sqlite3_int64 at, int n, void** out) {
  *out = nullptr;  // no mapped reads of the log: SQLite then reads it
  return SQLITE_OK;
}
int Unfetch(sqlite3_file*, sqlite3_int64, void*) { return SQLITE_OK; }

const sqlite3_io_methods kWalMethods = {
    3,        Close,      Read,        Write,     Truncate,   Sync,       FileSize,
    Lock,     Unlock,     CheckReservedLock,      FileControl, SectorSize, DeviceCharacteristics,
    ShmMap,   ShmLock,    ShmBarrier,  ShmUnmap,  Fetch,      Unfetch};

// Only the write-ahead log is wrapped; every other file is the default VFS's own.
int Open(sqlite3_vfs*, sqlite3_filename name, sqlite3_file* file, int flags, int* out_flags) {
  if (!(flags & SQLITE_OPEN_WAL)) return real_vfs->xOpen(real_vfs, name, file, flags, out_flags);
  WalFile* f = new (file) WalFile();
  f->base.pMethods = nullptr;
  f->real = reinterpret_cast<sqlite3_file*>(reinterpret_cast<char*>(file) + kRealOffset);
  f->real->pMethods = nullptr;
  int rc = real_vfs->xOpen(real_vfs, name, f->real, flags, out_flags);
  // SQLite closes the file, even after a failed open, exactly when pMethods is set.
  if (f->real->pMethods) f->base.pMethods = &kWalMethods;
  else f->~WalFile();
  return rc;
}

}  // namespace

const char* WalWriteBufferVfs() {
  static const char* const name = []() -> const char* {
    real_vfs = sqlite3_vfs_find(nullptr);
    if (!real_vfs || real_vfs->iVersion < 1) return nullptr;
    // A copy of the default VFS, pAppData included (its functions read it),
    // with our open and room for our file in front of its own.
    wal_vfs = *real_vfs;
    wal_vfs.pNext = nullptr;
    wal_vfs.zName = "gda-wal";
    wal_vfs.szOsFile = kRealOffset + real_vfs->szOsFile;
    wal_vfs.xOpen = Open;
    return sqlite3_vfs_register(&wal_vfs, /*makeDflt=*/0) == SQLITE_OK ? wal_vfs.zName : nullptr;
  }();
  return name;
}

}  // namespace gda::store
