"""Scene-time physics assembled per scene: geometry, contact law, wall loading, pore fluid, recorder."""
