# bench: see issue tracker; targets added by the bench module
