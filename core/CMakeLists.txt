# Pure algorithms (no DDS, no generated types, no YAML); modules land here issue by issue.
