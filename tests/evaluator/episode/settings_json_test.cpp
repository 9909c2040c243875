// filled by the field registry
