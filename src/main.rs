//! skewwind command-line interface.
use clap::{Parser, Subcommand};

/// A theory auditor for the skew-wind buffeting of long-span bridges.
#[derive(Debug, Parser)]
#[command(name = "skewwind", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// The floating-bridge structural model (thesis Ch. 4)
    Bridge(skewwind::bridge::cli::BridgeArgs),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Bridge(args) => skewwind::bridge::cli::run(args),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
