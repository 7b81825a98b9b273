//! Test and bench support for the phugoid workspace.
