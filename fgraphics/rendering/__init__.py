"""Rendering (§4): sampling of directions and points, with the pdfs the Monte Carlo estimators of §4.2.1 divide
by. Directions live in the local shading frame (n̂ = +z) unless a function says otherwise."""
