// Placeholder: filled by its issue.
namespace beams {}
