# populated below
