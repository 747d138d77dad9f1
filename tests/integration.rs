mod cli;
mod errors;
mod laws;
mod paper;
mod render;
mod support;
mod workloads;
