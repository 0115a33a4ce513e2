"""What every szn node shares: entry point, parameters, interface contract, stamps."""
