#pragma once
#include <new>

namespace boards {

// Static storage for an object that can only be built once main() has read the parameters
// (drivers configured from CAN node-IDs, subject-IDs). Placement construction into a member
// buffer: no heap. Never destroyed, like every other object of a board image.
template <class T>
class Late {
public:
    template <class... Args>
    T& emplace(Args&&... args) {
        object_ = ::new (static_cast<void*>(storage_)) T(static_cast<Args&&>(args)...);
        return *object_;
    }
    T* get() const { return object_; }
    explicit operator bool() const { return object_ != nullptr; }

private:
    alignas(T) unsigned char storage_[sizeof(T)];
    T* object_ = nullptr;
};

}  // namespace boards
