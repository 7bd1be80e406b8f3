// RAII ownership of HDF5 identifiers (hid_t) and scoped silencing of HDF5's error printing.
// Private to formats/: HDF5 never appears in a public header.
#pragma once

#include <hdf5.h>

#include <utility>

namespace csef::formats::detail {

/// Owns one hid_t and closes it with `Close` (H5Fclose, H5Dclose, ...). Never wrap the
/// predefined types (H5T_NATIVE_*, H5P_DEFAULT, ...): those must not be closed.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) noexcept : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  ~Handle() { close(); }

  hid_t get() const noexcept { return id_; }
  bool valid() const noexcept { return id_ >= 0; }
  explicit operator bool() const noexcept { return valid(); }

  /// Closes now. Returns false when HDF5 reports a failure, which matters for files: the
  /// final H5Fclose writes cached metadata and can fail (e.g. disk full).
  bool close() noexcept {
    if (id_ < 0) return true;
    const herr_t status = Close(id_);
    id_ = H5I_INVALID_HID;
    return status >= 0;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using FileHandle = Handle<H5Fclose>;
using DatasetHandle = Handle<H5Dclose>;
using DataspaceHandle = Handle<H5Sclose>;
using DatatypeHandle = Handle<H5Tclose>;
using AttributeHandle = Handle<H5Aclose>;
using PlistHandle = Handle<H5Pclose>;

/// While alive, HDF5 prints nothing to stderr on errors (H5Eset_auto2 with a null handler);
/// the previous handler is restored on destruction. Our functions turn the error stack into
/// one line instead (hdf5_error_detail). HDF5's auto-print setting is per thread in a
/// thread-safe build, so this affects the calling thread only.
class ErrorSilencer {
 public:
  ErrorSilencer() noexcept {
    saved_ok_ = H5Eget_auto2(H5E_DEFAULT, &func_, &data_) >= 0;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~ErrorSilencer() {
    if (saved_ok_) H5Eset_auto2(H5E_DEFAULT, func_, data_);
  }
  ErrorSilencer(const ErrorSilencer&) = delete;
  ErrorSilencer& operator=(const ErrorSilencer&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
  bool saved_ok_ = false;
};

}  // namespace csef::formats::detail
