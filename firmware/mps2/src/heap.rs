//! The heap: embedded-alloc's linked-list allocator on a static array,
//! wrapped to remember the most it ever held (the peak the report shows).

use core::alloc::{GlobalAlloc, Layout};
use core::mem::MaybeUninit;
use core::sync::atomic::{AtomicUsize, Ordering};

use embedded_alloc::LlffHeap;

/// Bytes of heap (memory.x says why not less); the rest of RAM is statics
/// and stack.
pub const SIZE: usize = 80 * 1024;

/// An allocator that records its peak use.
struct PeakHeap {
    heap: LlffHeap,
    peak: AtomicUsize,
}

// SAFETY: every call is passed on unchanged to embedded-alloc's heap, which
// upholds GlobalAlloc's contract; the peak is only read after it.
unsafe impl GlobalAlloc for PeakHeap {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's layout contract is the heap's.
        let p = unsafe { self.heap.alloc(layout) };
        self.peak.fetch_max(self.heap.used(), Ordering::Relaxed);
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above with this layout.
        unsafe { self.heap.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static HEAP: PeakHeap = PeakHeap {
    heap: LlffHeap::empty(),
    peak: AtomicUsize::new(0),
};

/// Hands the static array to the allocator; call once, first thing.
pub fn init() {
    static mut MEMORY: [MaybeUninit<u8>; SIZE] = [MaybeUninit::uninit(); SIZE];
    // SAFETY: called once at start-up, before any allocation; MEMORY is used
    // by nothing but the heap from here on.
    unsafe { HEAP.heap.init(core::ptr::addr_of_mut!(MEMORY) as usize, SIZE) }
}

/// The most bytes the heap held at once so far.
pub fn peak() -> usize {
    HEAP.peak.load(Ordering::Relaxed)
}
