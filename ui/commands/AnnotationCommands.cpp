#include "commands/AnnotationCommands.h"

#include "ProjectModel.h"

namespace cc::ui {

AddAnnotationCommand::AddAnnotationCommand(ProjectModel* m, Annotation a)
    : QUndoCommand(a.kind == "marker" ? QObject::tr("Add marker") : QObject::tr("Add polygon")), model_(m),
      annotation_(std::move(a)), index_(static_cast<int>(m->project().annotations.size())) {}
void AddAnnotationCommand::redo() {
  model_->insertAnnotation(index_, annotation_);
  model_->selectAnnotation(index_);
}
void AddAnnotationCommand::undo() { model_->removeAnnotation(index_); }

RemoveAnnotationCommand::RemoveAnnotationCommand(ProjectModel* m, int index)
    : QUndoCommand(QObject::tr("Delete annotation")), model_(m), annotation_(m->project().annotations.at(index)),
      index_(index) {}
void RemoveAnnotationCommand::redo() { model_->removeAnnotation(index_); }
void RemoveAnnotationCommand::undo() {
  model_->insertAnnotation(index_, annotation_);
  model_->selectAnnotation(index_);
}

EditAnnotationCommand::EditAnnotationCommand(ProjectModel* m, int index, Annotation after, const QString& text,
                                             int dragId)
    : QUndoCommand(text), model_(m), index_(index), dragId_(dragId), before_(m->project().annotations.at(index)),
      after_(std::move(after)) {}
void EditAnnotationCommand::redo() { model_->setAnnotation(index_, after_); }
void EditAnnotationCommand::undo() { model_->setAnnotation(index_, before_); }
bool EditAnnotationCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const EditAnnotationCommand*>(other);
  if (dragId_ == 0 || o->index_ != index_ || o->dragId_ != dragId_) return false;
  after_ = o->after_;
  return true;
}

SetPlotNoteCommand::SetPlotNoteCommand(ProjectModel* m, std::string plotId, ItemNote after)
    : QUndoCommand(QObject::tr("Note on plot %1").arg(QString::fromStdString(plotId))), model_(m),
      id_(std::move(plotId)), after_(std::move(after)) {
  const auto it = m->project().plotNotes.find(id_);
  if (it != m->project().plotNotes.end()) before_ = it->second;
}
void SetPlotNoteCommand::redo() { model_->setPlotNote(id_, after_); }
void SetPlotNoteCommand::undo() { model_->setPlotNote(id_, before_); }

}  // namespace cc::ui
