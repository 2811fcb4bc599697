// The "gda-wal" SQLite VFS: the default (unix) VFS with the write-ahead log's
// writes gathered. SQLite writes each WAL frame as two pwrite calls (its
// 24-byte header, then the page), about a dozen system calls for a turn; here
// consecutive writes to the -wal file collect in memory and reach the file as
// one write before anything can depend on them: before SQLite publishes the
// commit in the wal-index (its shared-memory barrier and locks), and before
// any read, sync, size, truncate or close of the log. A commit is in the file
// when it returns, as before: durability and what other processes see do not
// change. Thread-safety: as SQLite's file objects (one connection at a time).
#ifndef GDA_SERVER_STORE_WAL_WRITE_BUFFER_H_
#define GDA_SERVER_STORE_WAL_WRITE_BUFFER_H_

namespace gda::store {

// Registers the VFS once (not as the default) and returns its name for
// sqlite3_open_v2; nullptr when SQLite has no default VFS to wrap.
const char* WalWriteBufferVfs();

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_WAL_WRITE_BUFFER_H_
