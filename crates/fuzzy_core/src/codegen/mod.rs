//! Code export of the general [`Engine`](crate::engine::Engine) (feature `alloc`).
