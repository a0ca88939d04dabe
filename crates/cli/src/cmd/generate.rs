//! `rcpso generate --obstacles N --seed S [--size W] [--concave-share F]`.

use rcpso_plan::geometry::generate::{GenerateOptions, generate_toml};

use crate::{Failure, bad_input, emit};

/// Print a random valid map (convex and concave obstacles) as TOML on stdout;
/// the same seed gives the same map.
#[derive(clap::Args)]
pub(crate) struct Args {
    /// How many obstacles.
    #[arg(long)]
    obstacles: usize,
    /// The seed of the random generator.
    #[arg(long)]
    seed: u64,
    /// The side of the square workspace `[0, W]²`.
    #[arg(long, value_name = "W", default_value_t = GenerateOptions::default().size)]
    size: f64,
    /// The share of concave (U- and L-shaped) obstacles, from 0 to 1.
    #[arg(long, value_name = "F", default_value_t = GenerateOptions::default().concave_share)]
    concave_share: f64,
}

pub(crate) fn run(args: Args) -> Result<(), Failure> {
    let options = GenerateOptions {
        obstacles: args.obstacles,
        seed: args.seed,
        size: args.size,
        concave_share: args.concave_share,
    };
    emit(&generate_toml(&options).map_err(bad_input)?)
}
