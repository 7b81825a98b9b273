//! Placeholder: the Python bindings are filled in by their own issue.
