"""anatomy: the App. B anatomy folder (formats), fibre interpolation (fibres), the phantom (phantom),
summaries (summary) and pictures (render). See docs/INTERFACES.md §1."""
