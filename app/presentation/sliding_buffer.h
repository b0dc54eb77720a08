// A fixed-capacity FIFO whose contents are always one contiguous array in time order, so the
// live plots read a span of it without copying. The storage has some slack past the capacity;
// when writing reaches its end the live elements move back to the front (amortised O(1) per
// element). One allocation, at reset(): memory does not grow with the session's length.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace nf::op {

template <class T>
class SlidingBuffer {
public:
    SlidingBuffer() { reset(1); }
    explicit SlidingBuffer(std::size_t capacity) { reset(capacity); }

    /// Empty, holding at most `capacity` elements from now on (the oldest are dropped).
    void reset(std::size_t capacity) {
        capacity_ = std::max<std::size_t>(capacity, 1);
        // Slack of a quarter: the move-back then costs at most 4 copies per element pushed.
        std::vector<T> fresh(capacity_ + std::max<std::size_t>(capacity_ / 4, 16));
        data_.swap(fresh);
        begin_ = end_ = 0;
    }
    void clear() { begin_ = end_ = 0; }

    void push_back(const T& value) {
        if (size() == capacity_) ++begin_;
        if (end_ == data_.size()) {
            std::move(data_.begin() + static_cast<std::ptrdiff_t>(begin_),
                      data_.begin() + static_cast<std::ptrdiff_t>(end_), data_.begin());
            end_ -= begin_;
            begin_ = 0;
        }
        data_[end_++] = value;
    }
    /// Drop the n oldest elements (all of them when n >= size()).
    void popFront(std::size_t n) { begin_ += std::min(n, size()); }

    std::size_t size() const { return end_ - begin_; }
    bool empty() const { return end_ == begin_; }
    std::size_t capacity() const { return capacity_; }
    const T& operator[](std::size_t i) const { return data_[begin_ + i]; }
    const T& front() const { return data_[begin_]; }
    const T& back() const { return data_[end_ - 1]; }
    /// Valid until the next push_back() or reset().
    std::span<const T> view() const { return {data_.data() + begin_, size()}; }
    std::size_t memoryBytes() const { return data_.capacity() * sizeof(T); }

private:
    std::vector<T> data_;
    std::size_t capacity_ = 1, begin_ = 0, end_ = 0;
};

}  // namespace nf::op
