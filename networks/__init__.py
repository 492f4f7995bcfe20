"""networks: scenario generators for the paper's environments (bridges, islands, random)."""
