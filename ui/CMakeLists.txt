# ui: see issue tracker; targets added by the ui module
