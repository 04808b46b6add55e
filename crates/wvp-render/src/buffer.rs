//! A GPU buffer that is rewritten every frame and reallocated only when the data outgrows it.

/// Smallest allocation: wgpu rejects zero-sized vertex and index bindings, and tiny buffers
/// would be reallocated on almost every edit of the scene.
const MIN_CAPACITY: wgpu::BufferAddress = 256;

pub(crate) struct GrowableBuffer {
    label: &'static str,
    usage: wgpu::BufferUsages,
    buffer: wgpu::Buffer,
}

impl GrowableBuffer {
    pub(crate) fn new(
        device: &wgpu::Device,
        label: &'static str,
        usage: wgpu::BufferUsages,
    ) -> Self {
        let usage = usage | wgpu::BufferUsages::COPY_DST;
        Self {
            label,
            usage,
            buffer: create(device, label, usage, MIN_CAPACITY),
        }
    }

    /// Uploads `bytes` to the start of the buffer, growing it first if needed.
    ///
    /// `bytes.len()` must be a multiple of 4 (`wgpu::COPY_BUFFER_ALIGNMENT`); vertex positions
    /// and `u32` indices always are.
    pub(crate) fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let needed = bytes.len() as wgpu::BufferAddress;
        if needed > self.buffer.size() {
            // Doubling keeps a growing scene from reallocating on every frame.
            let capacity = needed.next_power_of_two().max(MIN_CAPACITY);
            self.buffer = create(device, self.label, self.usage, capacity);
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
    }

    pub(crate) fn slice(&self, byte_len: wgpu::BufferAddress) -> wgpu::BufferSlice<'_> {
        self.buffer.slice(..byte_len)
    }
}

fn create(
    device: &wgpu::Device,
    label: &str,
    usage: wgpu::BufferUsages,
    size: wgpu::BufferAddress,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage,
        mapped_at_creation: false,
    })
}
