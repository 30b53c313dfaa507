"""The robot side: brain, behaviour FSAs, vision, localization, motion and team comm."""
